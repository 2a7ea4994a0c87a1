-- The merges of an earlier consolidation of the same recipe (its file, $recipe), replaced by the new ones.
delete from consolidate_merges where recipe = $recipe;

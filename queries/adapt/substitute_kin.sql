-- Which way each (wanted, known) pair of queries/adapt/kinship.sql is kin (issue 44): sibling,
-- narrower (the known label is a kind of the wanted one), broader (the wanted one is a kind of the
-- known: a vaguer label, honey -> sweetener), same, one food, named or synonym. rules/cook.dl's
-- rejected_substitute reads it as substitute_kin. Needs queries/adapt/kinship.sql run first.
select wanted, known, how from kinship order by wanted, known;

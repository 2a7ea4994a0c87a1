-- How many functional units the knowledge base holds (foonkb.plan.planner.store_choices picks how to fill
-- the choice tables by it).
select count(*) from units;

-- The staged sources' paths made absolute, before fill.sql copies them into `sources` and
-- `load_warnings`: a path as given ('data/recipes/tea.txt') means nothing once the knowledge base
-- is queried from another folder. $given and $absolute are lists of the same length (loader/store.py
-- makes the absolute ones with os.path.abspath, from where the load runs).
update staged_sources s set path = a.absolute
from (select unnest($given::varchar[]) as given, unnest($absolute::varchar[]) as absolute) a
where s.path = a.given and a.absolute <> a.given;

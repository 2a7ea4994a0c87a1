-- Reference dishes whose vessel line does not suit the recipe's dish type (issue 44, item 6), with
-- why; `foonkb adapt` (the skeleton design, which follows the reference's vessel line) takes the
-- next candidate of dish_candidates.sql instead. The classes are facts of rules/cook_term.facts
-- ($facts: that file's path), read here as foonkb derive reads them (queries/derive/cook_classes.sql):
--   * a dish type that must be cooked (`dish type ... must be cooked`) whose food the line gathers
--     in a `serving` place (a plate): food is served there, not cooked (plain noodles dressed on
--     a plate are no line for a bolognese, whose food would be gathered on the plate, then heated);
--   * a dish type with a cooking vessel class (`cooked in`: a noodle dish, a soup, a rice dish, an
--     omelette, a stir-fry in a `stove vessel`) whose line heats its food in a vessel of no such
--     class, or, where the line has no heating step, gathers it in one (the skeleton adds its heat
--     where the food is gathered: egg noodles kneaded in a bowl are no line for a noodle dish).
-- Parameter: $lines (list of {recipe, object_id, type, gather: the vessel the skeleton gathers the
-- food in, heat: the line's heating vessel or null}, foonkb.adapt.compose.line_vessels).
-- One row per refused (recipe, dish), its reasons joined.
with term as (
    select kind, term, class
    from read_csv($facts, delim = '\t', header = false, quote = '', escape = '',
                  columns = {'kind': 'varchar', 'term': 'varchar', 'class': 'varchar'})
), line as (
    select l.recipe, l.object_id, label_text(l.type) as type, l.gather, l.heat
    from (select unnest($lines::struct(recipe integer, object_id integer, type varchar, gather varchar, heat varchar)[]) as l)
), cooked_type as (
    select label_text(term) as type from term where kind = 'dish type' and class = 'must be cooked'
), cooked_in as (
    select label_text(term) as type, class from term where kind = 'cooked in'
), reason as (
    select line.recipe, line.object_id,
           'gathers the food in [' || line.gather || '], where food is served, not cooked (place ' || line.gather
           || ' serving), and a ' || line.type || ' dish must be cooked' as why
    from line
    where line.type in (select type from cooked_type)
      and exists (select 1 from term where kind = 'place' and class = 'serving' and term = line.gather)
    union all
    select line.recipe, line.object_id,
           case when line.heat is not null then 'heats the food in [' || line.heat || ']'
                else 'has no heat, and gathers the food in [' || line.gather || ']' end
           || ', and a ' || line.type || ' dish is cooked in a '
           || string_agg(distinct c.class, ' or ' order by c.class) || ' (cooked in ' || line.type || ')' as why
    from line join cooked_in c using (type)
    where not exists (
          select 1 from cooked_in k join term p on p.kind = 'place' and p.class = k.class
          where k.type = line.type and p.term = coalesce(line.heat, line.gather)
      )
    group by line.recipe, line.object_id, line.type, line.heat, line.gather
)
select recipe, object_id, string_agg(why, '; ' order by why) as why
from reason
group by recipe, object_id
order by recipe, object_id;

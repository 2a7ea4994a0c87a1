-- Written objects whose identity hash is another object's (queries/load/normalise.sql): a load
-- stops rather than merge two distinct objects. With 64-bit hashes this needs billions of objects.
select count(*) from written_objects where not same;

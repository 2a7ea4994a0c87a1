-- Whether this connection's database is already locked down as queries/catalog/sandbox.sql
-- leaves it: external access off and the configuration locked.
select current_setting('enable_external_access') as external_access,
       current_setting('lock_configuration') as locked;

-- object(o, label, container): every object; container '' when it has none.
select object_id, label, coalesce(container, '') from objects

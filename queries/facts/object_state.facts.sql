-- object_state(o, state): the states of each object.
select object_id, state from object_states

-- The knowledge base's motions and their success rates (motion.txt), for `foonkb consolidate`'s
-- default motion cost (one minus the rate) and its test of a known motion.
select motion, success_rate from motions;

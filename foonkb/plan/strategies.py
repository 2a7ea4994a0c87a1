"""The planning strategies by name: the one list the planner, the solver and the CLI share.

A light module (no DuckDB, no solver), so ``foonkb --help`` lists the strategies without loading
the planner. What each strategy does lives in :mod:`foonkb.plan.planner` (greedy: a candidates query in
``queries/plan/candidates/``) and :mod:`foonkb.plan.optimal` (optimal: ``rules/optimal_tree.lp``).
"""

from __future__ import annotations

DEFAULT_STRATEGIES = ("idfs", "h1", "h2")  # greedy, among the shallowest producers: trees replay
PAPER_STRATEGIES = ("paper-idfs", "paper-h1", "paper-h2")  # the seed paper's searches, exactly
OPTIMAL_STRATEGIES = ("fewest-units", "most-reliable", "fewest-inputs")  # provably best trees (clingo)
GREEDY_STRATEGIES = DEFAULT_STRATEGIES + PAPER_STRATEGIES  # one choice per object (choice.sql)
# With a human helper (clingo too): the fewest human steps for a plan that meets a success threshold.
WITH_HUMAN = "with-human"
HELPER_STRATEGIES = (WITH_HUMAN,)
TREE_STRATEGIES = DEFAULT_STRATEGIES + OPTIMAL_STRATEGIES + PAPER_STRATEGIES  # plan --all's default
# Optimal plans by Fast Downward from the goal's PDDL problem (the planning extra): the fewest
# actions, or with action costs from -log(success rate) the most reliable (plan -s pddl --costs).
PDDL = "pddl"
PDDL_COSTS = "pddl-costs"
PDDL_STRATEGIES = (PDDL, PDDL_COSTS)
STRATEGIES = TREE_STRATEGIES + HELPER_STRATEGIES + PDDL_STRATEGIES
DEFAULT_TIME_LIMIT = 10.0  # seconds per goal for the optimal strategies

# foonkb adapt: the strategy that plans the reference dish and the added ingredients, and the
# Jaro-Winkler similarity at which two labels that differ are taken as the same thing.
DEFAULT_ADAPT_STRATEGY = "fewest-units"
# How adapt makes a tree (adapt --design, foonkb.adapt.compose): "skeleton" (the default), the recipe's own
# ingredients prepared and joined on a dish skeleton; "edit", the reference dish's tree edited forward.
ADAPT_DESIGNS = ("edit", "skeleton")
DEFAULT_ADAPT_DESIGN = "skeleton"
DEFAULT_THRESHOLD = 0.9
# At most this many steps make an ingredient added to an adapted dish (adapt --max-added-steps):
# 5 or more is a detour no cook takes for one ingredient (issue 21).
DEFAULT_MAX_ADDED_STEPS = 4

# FOON's levels of detail (FOON_API's): what of an object a goal is matched by (plan --level).
LEVELS = {1: "the label", 2: "the label and states", 3: "the whole object"}
FULL_DETAIL = 3
NEIGHBOURHOOD_LIMIT = 60  # foonkb view: units on the page, nearest first (200 around olive oil is a hairball)

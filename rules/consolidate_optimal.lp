% The best consolidated tree of one recipe, as an answer set program (clingo, the Potassco solver).
%
% foonkb consolidate first builds trees greedily, each candidate in turn the backbone, repaired
% forward until check passes (foonkb/llm/consolidate.py). The best of those (the greedy tree) and
% the steps of every tree built for the recipe that check found no defect in (the pool) are the
% facts here. The solver does not choose whether to keep a step: every object the greedy tree
% makes must still be made, and it chooses, for each object that is needed, which step of the pool
% makes it; a greedy step is left out only when a step the greedy tree lacks makes one of its
% objects instead. So no needed step can be dropped to win the objective: the hard constraints are
% that the tree replays (every step's inputs made by an earlier step, or given) and that every
% listed ingredient reaches the dish. Among the trees meeting them, lexicographically:
%   1. the fewest steps not from the candidates (bridged from the FOON, or added);
%   2. the most candidate agreement: summed over the needed objects, how many candidates have the
%      step chosen to make it (per object, not per step, so splitting a step into two gains
%      nothing);
%   3. the cheapest motions (summed over the steps, the cost scaled to whole numbers);
%   4. then, as a tie-break, the fewest steps that are not the greedy tree's own.
% foonkb.llm.optimise writes the facts (optimise.facts_text()) and solves; by hand:
%   python -m clingo rules/consolidate_optimal.lp FACTS.lp
%
% Facts:
%   step(S)          S is a step of the pool (a step of a tree built for the recipe, no defect in it).
%   greedy(S)        S is a step of the greedy tree.
%   from_candidates(S)  some candidate has S (not a FOON bridge, not added).
%   agreement(S, N)  N candidates have S (N >= 1).
%   cost(S, C)       the cost of S's motion, times 1000, rounded.
%   makes(S, O)      S outputs object O (bare tools aside).
%   needs(S, O)      S takes O in (the utensil rule applied), and O is not given: neither the
%                    kitchen holds it nor the cook brings it (a raw listed food, as listed).
%   kept(O)          the greedy tree makes O and O is not given: some step must still make it.
%   given(O)         a step of the pool makes O, and O is given all the same.
%   goal(O)          the dish: the object the greedy tree's last step makes.
%   dish(L)          L is the dish's label or one of its ingredients.
%   holds(S, M, L)   an object of step S (in or out) labelled M holds the ingredient L.
%   listed(L)        the recipe lists the ingredient L.

% needed(O): an object the tree must make: the dish, what the greedy tree makes, and whatever a
% step of the tree takes in that is not given.
needed(O) :- goal(O).
needed(O) :- kept(O).
needed(O) :- use(S), needs(S, O).

% produce(O, S): S is the step chosen to make the needed object O, exactly one for each.
1 { produce(O, S) : makes(S, O) } 1 :- needed(O).

% use(S): S is a step of the tree: the chosen maker of some needed object, or a step of the greedy
% tree that no step outside it replaces. A greedy step is left out only when a step the greedy
% tree does not have makes one of its objects (replaced): the solver swaps producers, it does not
% drop a step because other greedy steps happen to make the same objects.
use(S) :- produce(_, S).
use(S) :- greedy(S), not replaced(S).
replaced(S) :- greedy(S), makes(S, O), kept(O), use(T), not greedy(T), makes(T, O).

% ok(S): S can run: every object it needs is made by a step that can run. The condition is
% positive, so an object is made only by a finite sequence of steps from what is given: steps
% that feed each other in a cycle support nothing. made(O): a step that can run makes O.
ok(S) :- use(S), made(O) : needs(S, O).
made(O) :- ok(S), makes(S, O).

% The tree is made of the greedy tree's objects: a step of it takes in only what is given or what
% the greedy tree makes, and makes only those (so no food, no mixture the greedy tree lacks creeps
% in, and the tree cannot grow to gather agreement).
:- use(S), needs(S, O), not kept(O).
:- use(S), makes(S, O), not kept(O), not given(O).

% The tree replays and makes the dish.
:- use(S), not ok(S).
:- goal(O), not made(O).

% last(S): the step chosen to make the dish, which comes last: what any other step takes in is
% made by a step other than it (early), so the others run before it.
last(S) :- goal(O), produce(O, S).
early(O) :- ok(T), makes(T, O), not last(T).
:- use(T), not last(T), needs(T, O), not early(O).

% reach(L): the ingredient L reaches the dish: it is the dish or in it, or in a mixture of the
% tree whose label reaches it (check's never-reaches, rules/check.dl). Every listed one does.
reach(L) :- dish(L).
reach(L) :- reach(M), use(S), holds(S, M, L).
:- listed(L), not reach(L).

% The answer: the steps of the tree, and the dish's step.
#show use/1.
#show last/1.

% ---- the objective, lexicographic (higher priority first) ---------------------------------
#minimize { 1@4,S : use(S), not from_candidates(S) }.
#maximize { N@3,O : produce(O, S), agreement(S, N) }.
#minimize { C@2,S : use(S), cost(S, C) }.
#minimize { 1@1,S : use(S), not greedy(S) }.

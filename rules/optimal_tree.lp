% The best task tree for one goal, as an answer set program (clingo, the Potassco solver).
%
% A tree is a set of steps (functional units) that some order runs from the kitchen, every step's
% required inputs made first, and that makes the goal: exactly what foonkb validate checks.
% Among those trees the solver finds the best under one objective and proves it optimal.
% foonkb plan -s fewest-units (most-reliable, fewest-inputs) runs it in-process; by hand:
%   python -m clingo rules/optimal_tree.lp FACTS.lp
% where FACTS.lp is what foonkb.optimal.facts_text() writes for one goal.
%
% Facts (foonkb writes them from queries/plan/optimal_candidates.sql, for one goal):
%   goal(G)          the goal object G (not a kitchen item, and reachable).
%   unit(U)          U is a candidate step: a feasible unit in the goal's backward closure.
%   rank(U, R)       U is the R-th candidate in unit id order (1: the lowest id).
%   makes(U, O)      U produces O, an object of that closure (bare tools are never produced).
%   needs(U, O)      U requires O (the utensil rule applied) and the kitchen does not have O.
%   inputs(U, N)     U has N input objects as written (the paper's H2 counts these).
%   cost(U, W)       U's motion succeeds with rate p > 0; W = round(-ln(p) * 1000000).
%   unrated(U)       motion.txt gives U's motion no rate (or 0): a tree using U succeeds with probability 0.
%   rate_class(U, C) U's motion rate is the C-th distinct rate (the exact re-check counts these).
%   objective(X)     what to optimise: fewest_units, most_reliable or fewest_inputs.

% ---- trees ---------------------------------------------------------------------------------

% use(U): U is a step of the tree; any set of candidates may be tried.
{ use(U) : unit(U) }.

% ok(U): step U can run: it is used and every object it needs is made. The condition is positive,
% so under the stable-model semantics an object is made only by a finite sequence of steps from
% the kitchen: steps that feed each other in a cycle support nothing.
ok(U) :- use(U), made(O) : needs(U, O).

% made(O): some step that can run makes O.
made(O) :- ok(U), makes(U, O).

% Every step of the tree runs, and the tree makes the goal.
:- use(U), not ok(U).
:- goal(G), not made(G).

% zero: a step's motion is unrated, so the tree's success probability (the product of its steps'
% rates) is 0 whatever the other steps are.
zero :- use(U), unrated(U).

% The answer: the steps of the tree.
#show use/1.

% ---- objectives ----------------------------------------------------------------------------
% priority(X, M, P): under objective X, measure M is minimised at priority P (higher first).
% Measures: units (steps), inputs (input objects summed over steps), zero (the probability is 0),
% log (the sum of -ln(rate) over steps, scaled: the probability, as long as it is not 0).
% A step shared by two branches is one atom use(U), so it counts once.
priority(fewest_units, units, 4).  priority(fewest_units, zero, 3).  priority(fewest_units, log, 2).
priority(most_reliable, zero, 4).  priority(most_reliable, log, 3).  priority(most_reliable, units, 2).
priority(fewest_inputs, inputs, 4). priority(fewest_inputs, zero, 3). priority(fewest_inputs, log, 2).

% exact_probability: the rounded log weights are not to be used (the exact re-check below has
% fixed the success probability itself), so the zero and log measures are left out.
#minimize { 1@P,U,units : use(U), objective(X), priority(X, units, P) }.
#minimize { N@P,U,inputs : use(U), inputs(U, N), objective(X), priority(X, inputs, P) }.
#minimize { 1@P,zero : zero, objective(X), priority(X, zero, P), not exact_probability }.
#minimize { W@P,U,log : use(U), cost(U, W), not zero, objective(X), priority(X, log, P), not exact_probability }.

% The last tie-break, below every objective: among equally good trees, the one that uses the
% lowest unit id where they differ (priority -R for the R-th candidate: a lower id matters more).
#minimize { 1@-R,U,id : rank(U, R), not use(U) }.

% ---- exact re-check of the success probability ---------------------------------------------
% The log weights are rounded, so two trees whose probabilities differ by less than the rounding
% could be ordered wrongly. foonkb re-checks: it fixes the measures above the probability at their
% optimum, enumerates the count vectors below (how many steps of each rate) of every tree within
% the rounding bound, compares their products exactly, and solves again among the best vectors.

#program fix_units(k).
% fix_units(k): the tree has exactly k steps.
:- not #count { U : use(U) } = k.

#program fix_inputs(k).
% fix_inputs(k): the tree's steps have k input objects in all.
:- not #sum { N,U : use(U), inputs(U, N) } = k.

#program within(k).
% within(k): the tree's probability is not 0 and its rounded log weight is at most k.
:- zero.
:- #sum { W,U : use(U), cost(U, W) } > k.

#program counts.
% class_count(C, N): the tree has N steps whose motion rate is the C-th distinct rate.
class_count(C, N) :- rate_class(_, C), N = #count { U : use(U), rate_class(U, C) }.
#show class_count/2.
% Enumerate trees up to these counts: one answer per count vector, not per tree.
#project class_count/2.

#program exact.
% Among the count vectors given as allowed(V, C, N) (vector V has N steps of rate class C), all of
% the best exact probability: the tree's counts are one of them; the log measure is left out.
exact_probability.
fits(V) :- allowed(V, _, _), class_count(C, N) : allowed(V, C, N).
:- not fits(_).

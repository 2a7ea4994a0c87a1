% The best task tree for one goal, as an answer set program (clingo, the Potassco solver).
%
% A tree is a set of steps (functional units) that some order runs from the kitchen, every step's
% required inputs made first, and that makes the goal: exactly what foonkb validate checks.
% Among those trees the solver finds the best under one objective and proves it optimal. With a
% human helper (the weighted FOON of Paulius et al. 2019), each step is also given to the robot or
% the human, and the tree and that allocation are chosen together, not one after the other.
% foonkb plan -s fewest-units (most-reliable, fewest-inputs, with-human) runs it in-process; by hand:
%   python -m clingo rules/optimal_tree.lp FACTS.lp
% where FACTS.lp is what foonkb.plan.optimal.facts_text() writes for one goal.
%
% Facts (foonkb writes them from queries/plan/optimal_candidates.sql, for one goal):
%   goal(G)          the goal object G (not a kitchen item, and reachable).
%   unit(U)          U is a candidate step: a feasible unit in the goal's backward closure.
%   rank(U, R)       U is the R-th candidate in unit id order (1: the lowest id).
%   candidates(N)    there are N candidates (the allocation's tie-break ranks below the tree's).
%   makes(U, O)      U produces O, an object of that closure (bare tools are never produced).
%   needs(U, O)      U requires O (the utensil rule applied) and the kitchen does not have O.
%   inputs(U, N)     U has N input objects as written (the paper's H2 counts these).
%   rated(U, A, W, C)  A (robot or human) may do step U, with success rate p > 0: W =
%                    round(-ln(p) * 1000000), and p is the C-th distinct rate (the exact re-check
%                    counts these). Without a human helper every candidate has the robot alone; with
%                    one, the robot may do U only when motion.txt rates U's motion above 0, and the
%                    human when the human's rate for it is above 0.
%   unrated(U, A)    A may do U, but its rate is unknown or 0: a tree where A does U succeeds with
%                    probability 0 (only the robot, without a helper: with one, such a step is the human's).
%   helper           a human helper may do steps (without it, every step is the robot's).
%   objective(X)     what to optimise: fewest_units, most_reliable, fewest_inputs or with_human.
%   profile(U, P)    with a helper, both may do U, and (robot's rate, human's rate) at U is the P-th
%                    distinct pair of rates.
%   swap_gains(P, Q) r_P * h_Q > h_P * r_Q, exactly: a plan in which the human does a step of profile
%                    P and the robot one of profile Q succeeds less often than the same tree with
%                    the two swapped (as many human steps), so it is never the best.
%   swap_ties(P, Q)  r_P * h_Q = h_P * r_Q, exactly (P = Q among them): swapping two such steps
%                    changes nothing but who does which.

% ---- trees ---------------------------------------------------------------------------------

% use(U): U is a step of the tree; any set of candidates may be tried.
{ use(U) : unit(U) }.

% ok(U): step U can run: it is used and every object it needs is made. The condition is positive,
% so under the stable-model semantics an object is made only by a finite sequence of steps from
% the kitchen: steps that feed each other in a cycle support nothing.
ok(U) :- use(U), made(O) : needs(U, O).

% made(O): some step that can run makes O.
made(O) :- ok(U), makes(U, O).

% actor(U, A): A may do step U.
actor(U, A) :- rated(U, A, _, _).
actor(U, A) :- unrated(U, A).

% by(U, A): actor A does step U; every step of the tree has exactly one actor who may do it: the
% robot, its only actor, without a helper (helper: the facts give the human as an actor too).
by(U, A) :- use(U), actor(U, A), not helper.
1 { by(U, A) : actor(U, A) } 1 :- use(U), helper.

% Never the best (see swap_gains and swap_ties): such plans are left out to spare the search. A
% swap of tied steps that gives the robot the lower unit id wins the allocation's tie-break below.
:- by(U, human), by(V, robot), profile(U, P), profile(V, Q), swap_gains(P, Q).
:- by(U, human), by(V, robot), profile(U, P), profile(V, Q), swap_ties(P, Q), U < V.

% Every step of the tree runs, and the tree makes the goal.
:- use(U), not ok(U).
:- goal(G), not made(G).

% zero: a step's actor has no rate for it, so the tree's success probability (the product of its
% steps' rates, each its actor's) is 0 whatever the other steps are.
zero :- by(U, A), unrated(U, A).

% The answer: the steps of the tree, and those the human does (the robot does the others).
#show use/1.
#show by(U, human) : by(U, human).

% ---- objectives ----------------------------------------------------------------------------
% priority(X, M, P): under objective X, measure M is minimised at priority P (higher first).
% Measures: units (steps), inputs (input objects summed over steps), zero (the probability is 0),
% log (the sum of -ln(rate) over steps, scaled: the probability, as long as it is not 0), humans
% (steps the human does). A step shared by two branches is one atom use(U), so it counts once.
% with_human is the first solve of the with-human strategy, under within(k) below: the fewest
% human steps of any plan whose rounded weight could meet the success threshold (no plan with fewer
% meets it exactly), then the most reliable of those; foonkb.plan.optimal re-checks it exactly, and
% only when it falls short of the threshold goes on with most_reliable and cap_humans(k + 1), ...
priority(fewest_units, units, 4).  priority(fewest_units, zero, 3).  priority(fewest_units, log, 2).
priority(most_reliable, zero, 4).  priority(most_reliable, log, 3).  priority(most_reliable, units, 2).
priority(most_reliable, humans, 1).
priority(fewest_inputs, inputs, 4). priority(fewest_inputs, zero, 3). priority(fewest_inputs, log, 2).
priority(with_human, humans, 5).  priority(with_human, zero, 4).  priority(with_human, log, 3).
priority(with_human, units, 2).

% exact_probability: the rounded log weights are not to be used (the exact re-check below has
% fixed the success probability itself), so the zero and log measures are left out.
#minimize { 1@P,U,units : use(U), objective(X), priority(X, units, P) }.
#minimize { N@P,U,inputs : use(U), inputs(U, N), objective(X), priority(X, inputs, P) }.
#minimize { 1@P,zero : zero, objective(X), priority(X, zero, P), not exact_probability }.
#minimize { W@P,U,log : by(U, A), rated(U, A, W, _), not zero, objective(X), priority(X, log, P), not exact_probability }.
#minimize { 1@P,U,humans : by(U, human), objective(X), priority(X, humans, P) }.

% The last tie-breaks, below every objective: among equally good trees, the one that uses the
% lowest unit id where they differ (priority -R for the R-th candidate: a lower id matters more);
% then, for the same tree, the allocation in which the robot does the lowest unit id where they
% differ (priorities below all of the tree's).
#minimize { 1@-R,U,id : rank(U, R), not use(U) }.
#minimize { 1@-R-N,U,human_id : rank(U, R), by(U, human), candidates(N) }.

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
% within(k): the tree's probability is not 0 and its rounded log weight is at most k. The with-human
% strategy's first solve gives k = floor(-ln(P) * 1000000 + candidates / 2) + 1 for the success
% threshold P: every tree whose exact probability is at least P passes (rounding moves a step's
% weight by at most a half), and one that passes may still fall short of P: the exact test is foonkb's.
:- zero.
:- #sum { W,U : by(U, A), rated(U, A, W, _) } > k.

#program cap_humans(k).
% cap_humans(k): the human does at most k steps.
:- #count { U : by(U, human) } > k.

#program counts.
% class_count(C, N): the tree has N steps whose actor's rate is the C-th distinct rate.
class_count(C, N) :- rated(_, _, _, C), N = #count { U : by(U, A), rated(U, A, _, C) }.
#show class_count/2.
% Enumerate trees up to these counts: one answer per count vector, not per tree.
#project class_count/2.

#program exact.
% Among the count vectors given as allowed(V, C, N) (vector V has N steps of rate class C), all of
% the best exact probability: the tree's counts are one of them; the log measure is left out.
exact_probability.
fits(V) :- allowed(V, _, _), class_count(C, N) : allowed(V, C, N).
:- not fits(_).

"""The PDDL and plan readers: the quirks of real files, and one clear line for bad input."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

import aspexplain
from aspexplain.errors import (
    InputError,
    InvalidPlanError,
    PDDLSemanticError,
    PDDLSyntaxError,
    PlanError,
    UnsupportedError,
)
from aspexplain.pddl.plan import parse_compact, parse_plan_file
from aspexplain.pddl.sexpr import Source
from aspexplain.task.sources import load
from conftest import DATA, EXAMPLES, run_cli

COKE = EXAMPLES / "coke"
COKE_DOMAIN = (COKE / "domain.pddl").read_text()
COKE_PROBLEM = (COKE / "problem.pddl").read_text()

TYPED = """
(define (domain Typed)
  (:requirements :strips :typing :equality :negative-preconditions :action-costs)
  (:types Vehicle Place - object Truck - Vehicle Cargo)
  (:constants Depot - Place)
  (:predicates (AT ?v - (either Vehicle Cargo) ?p - Place) (in ?x ?x))
  (:functions (total-cost) - number)
  (:action Drive
    :parameters (?t - Truck ?from ?to - Place)
    :precondition (and (AT ?t ?from) (not (= ?from ?to)))
    :effect (and (not (AT ?t ?from)) (AT ?t ?to) (increase (total-cost) 1))))
"""
TYPED_PROBLEM = """
(define (problem P) (:domain typed)
  (:objects T1 - truck Home - place Box - cargo)
  (:INIT (at t1 home) (= (total-cost) 0))
  (:goal (AND (at T1 depot))))
"""


def test_case_insensitive_names_keep_declared_spelling() -> None:
    task = load(TYPED, TYPED_PROBLEM, "0: (DRIVE t1 HOME depot) [1]").task
    assert str(task.steps[0]) == "(Drive T1 Home Depot)"
    assert [str(f) for f in task.steps[0].precondition] == ["(AT T1 Home)"]
    assert [str(a) for a in task.steps[0].add] == ["(AT T1 Depot)"]
    assert [str(f) for f in task.goal] == ["(AT T1 Depot)"]


def test_equality_is_checked_when_grounding() -> None:
    with pytest.raises(InvalidPlanError, match=r"unsatisfied \(not \(= Home Home\)\)"):
        aspexplain.validate_plan(TYPED, TYPED_PROBLEM, "(drive t1 home home)")


def test_wrongly_typed_object_names_the_step() -> None:
    with pytest.raises(PlanError, match=r"step 0 \(drive box home depot\): object 'Box' is of "
                                        r"type Cargo, but parameter \?t of 'Drive' needs Truck"):
        load(TYPED, TYPED_PROBLEM, "(drive box home depot)")


@pytest.mark.parametrize(
    ("plan", "message"),
    [
        ("(fly t1 home depot)", r"<plan>:1:1: step 0 \(fly t1 home depot\): unknown action 'fly'"),
        ("(drive t1 home)", r"step 0 \(drive t1 home\): action 'Drive' takes 3 argument\(s\), given 2"),
        ("(drive t1 home moon)", r"step 0 \(drive t1 home moon\): unknown object 'moon'"),
        ("(drive t1 home depot);(fly)", r"<plan>:1:23: step 1 \(fly\): unknown action"),
    ],
)
def test_bad_plan_steps_are_named(plan: str, message: str) -> None:
    with pytest.raises(PlanError, match=message):
        load(TYPED, TYPED_PROBLEM, plan)


def test_ipc_plan_file_format() -> None:
    text = "; a comment\n\n0: (Serve coke) [1]\n  1.000: (REFILLFRIDGE Coke)  ; again\n; cost = 2 (unit cost)\n"
    steps = parse_plan_file(text, "plan")
    assert [(s.action, s.args, s.location.line) for s in steps] == [
        ("Serve", ("coke",), 3),
        ("REFILLFRIDGE", ("Coke",), 4),
    ]
    assert parse_compact("(Serve coke); (RefillFridge coke)")[1].location.column == 15
    assert parse_compact("") == []


@pytest.mark.parametrize("newline", ["\r", "\r\n", "\n"])
def test_every_line_ending_reads_alike(newline: str, tmp_path) -> None:
    # a CR-only file that starts with a comment was once read as one comment line: "empty"
    paths = []
    for name in ("domain.pddl", "problem.pddl", "plan"):
        paths.append(tmp_path / name)
        paths[-1].write_bytes((COKE / name).read_bytes().replace(b"\n", newline.encode()))
    assert load(*paths).task == load(COKE_DOMAIN, COKE_PROBLEM, COKE / "plan").task


def test_line_numbers_count_cr_crlf_and_lf_only() -> None:
    domain = "; a\r(define (domain d) ; b\r\n(:predicates (p))\n\f\x85(:action a :effect (q)))"
    with pytest.raises(PDDLSemanticError, match=r"^<domain>:4:22: action 'a': undefined predicate"):
        load(domain, "(define (problem p) (:domain d) (:goal (and)))", "")
    # a form feed is no line break in the plan either (str.splitlines would count one)
    with pytest.raises(PlanError, match=r"^plan:3:1: expected a step"):
        parse_plan_file("; x\r(serve coke)\f\r\nserve coke\n", "plan")


def test_plan_line_that_is_not_a_step() -> None:
    with pytest.raises(PlanError, match=r"^plan:2:1: expected a step such as \(action arg ...\)"):
        parse_plan_file("(a)\nserve coke\n", "plan")


def test_invalid_plan_names_step_and_facts() -> None:
    with pytest.raises(InvalidPlanError) as caught:
        aspexplain.validate_plan(COKE / "domain.pddl", COKE / "problem.pddl",
                                 "(RefillFridge coke);(Serve coke)")
    assert str(caught.value) == (
        "<plan>:1: step 0 (RefillFridge coke) is not applicable: unsatisfied "
        "(not (inFridge coke))"
    )
    assert caught.value.exit_code == 1


def test_unmet_goal_names_the_facts() -> None:
    with pytest.raises(InvalidPlanError, match=r"goal is not reached after 1 step\(s\): unmet "
                                               r"\(inFridge coke\)$"):
        aspexplain.validate_plan(COKE / "domain.pddl", COKE / "problem.pddl", "(Serve coke)")


@pytest.mark.parametrize(
    ("domain", "error", "message"),
    [
        ("(define (domain d) (:predicates (p))", PDDLSyntaxError, r"<domain>:1:1: '\(' is never closed"),
        ("(define (domain d)))", PDDLSyntaxError, r"<domain>:1:20: unexpected '\)'"),
        ("(define (domain d) (:predicate (p)))", PDDLSyntaxError,
         r"<domain>:1:20: unknown section keyword ':predicate'"),
        ("(define (domain d) (:requirements :object-fluents))", UnsupportedError,
         r"requirement :object-fluents \(object fluents\) is not supported"),
        ("(define (domain d) (:requirements :continuous-effects))", UnsupportedError,
         "continuous effects"),
        ("(define (domain d) (:requirements :derived-predicates))", UnsupportedError,
         "derived predicates"),
        ("(define (domain d) (:requirements :strips :foo))", PDDLSyntaxError,
         "unknown requirement ':foo'"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (q)))",
         PDDLSemanticError, r"<domain>:1:78: action 'a': undefined predicate 'q'"),
        ("(define (domain d) (:predicates (p ?x)) (:action a :parameters () :effect (p)))",
         PDDLSemanticError, r"predicate 'p' takes 1 argument\(s\), given 0"),
        ("(define (domain d) (:predicates (p ?x - thing)))", PDDLSemanticError,
         "undefined type 'thing'"),
        ("(define (domain d) (:predicates (p ?x)) (:action a :parameters () :effect (p ?y)))",
         PDDLSemanticError, "undefined variable '\\?y'"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters ()) (:action A :parameters ()))",
         PDDLSemanticError, r"action 'A' is declared twice \(first at <domain>:1:47\)"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (or (p) (< 1 0))))",
         UnsupportedError, r"numeric comparisons \('<'\) are not supported in preconditions$"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (not (> 1 0))))",
         UnsupportedError, r"numeric comparisons \('>'\) are not supported in preconditions$"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters () :effect (when (p) (assign (f) 1))))",
         UnsupportedError, r"numeric effects \('assign'\) are not supported$"),
        ("(define (domain d) (:predicates (p)) (:action a :parameters () :effect (forall (?x) (p ?x))))",
         PDDLSemanticError, r"predicate 'p' takes 0 argument\(s\), given 1"),
        ("(define (domain d) (:predicates (p ?x)) (:action a :parameters () :precondition (exists (?x) (p ?y))))",
         PDDLSemanticError, r"undefined variable '\?y'"),
        ("(define (domain d) (:durative-action a))", PDDLSyntaxError,
         "durative action 'a' has no :duration"),
        ("(define (domain d) (:durative-action a :parameters () :duration (= ?duration 1) "
         ":condition (at 5 (p))))", UnsupportedError, "timed literals are not"),
        ("(define (problem p) (:domain d))", PDDLSyntaxError, "this is a problem file, expected a domain"),
        ("", PDDLSyntaxError, "empty file"),
    ],
)
def test_bad_domains(domain: str, error: type[Exception], message: str) -> None:
    text = domain or "; only a comment"
    with pytest.raises(error, match=message):
        load(text if "(" in text else text + " ()", "(define (problem p) (:domain d) (:goal (and)))",
             "")


@pytest.mark.parametrize(
    ("text", "found"),
    [("hello world", "'hello'"), ("(problem p) (x)", r"'\(problem ...\)'"), ("(())", "a list")],
)
def test_a_file_without_define_says_what_it_found(text: str, found: str) -> None:
    # not "unexpected text after the closing ')' of define": there is no define
    with pytest.raises(PDDLSyntaxError, match=rf"^<problem>:1:1: expected \(define \(problem NAME\) "
                                              rf"\.\.\.\), found {found}$"):
        load(COKE_DOMAIN, text + "\n()", "")


@pytest.mark.parametrize(
    ("goal", "message"),
    [
        ("(or (inFridge coke) (preference p (served coke)))",
         r"preferences \('preference'\) are not supported in goals$"),
        ("(not (exists (?d - drink) (> (served ?d) 1)))",
         r"numeric comparisons \('>'\) are not supported in goals$"),
    ],
)
def test_unsupported_goals_say_they_are_goals(goal: str, message: str) -> None:
    problem = COKE_PROBLEM.replace("(:goal (and (served coke) (inFridge coke)))", f"(:goal {goal})")
    with pytest.raises(UnsupportedError, match=message):
        load(COKE_DOMAIN, problem, "")


def test_a_name_declared_nowhere_is_an_untyped_object_with_one_warning() -> None:
    # as plan-explainer reads it; once was "undefined object 'pepsi'"
    problem = COKE_PROBLEM.replace("(:init (inFridge coke))",
                                   "(:init (inFridge coke) (inFridge Pepsi))").replace(
        "(served coke)", "(served coke) (not (served PEPSI))")
    loaded = load(COKE_DOMAIN, problem, "(Serve coke);(RefillFridge coke)")
    assert loaded.warnings == ("<problem>:5:36: 'Pepsi' is declared nowhere (neither a domain "
                               "constant nor a problem object); reading it as an untyped object",)
    assert loaded.problem.objects["pepsi"].types == ("object",)
    assert "(inFridge Pepsi)" in {str(a) for a in loaded.task.init}
    # a plan step still may not name an object that no file uses
    with pytest.raises(PlanError, match=r"step 0 \(Serve sprite\): unknown object 'sprite'"):
        load(COKE_DOMAIN, problem, "(Serve sprite)")
    # nor give an untyped one where a type is wanted
    with pytest.raises(PlanError, match=r"object 'Pepsi' is of type object, but parameter \?d"):
        load(COKE_DOMAIN, problem, "(Serve pepsi)")


def test_duplicate_object() -> None:
    problem = COKE_PROBLEM.replace("(:objects coke - drink)", "(:objects coke coke - drink)")
    with pytest.raises(PDDLSemanticError, match="object 'coke' is declared twice"):
        load(COKE_DOMAIN, problem, "(Serve coke)")


def test_files_that_cannot_be_read(tmp_path) -> None:
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"\x00\x01\x02")
    latin = tmp_path / "latin.pddl"
    latin.write_bytes(b"(define (domain caf\xe9))")
    for path, message in [
        (tmp_path / "missing.pddl", "missing.pddl: no such file"),
        (tmp_path, "is a directory, expected a file"),
        (binary, "is a binary file"),
        (latin, "latin.pddl:1:20: is not UTF-8 text"),
    ]:
        with pytest.raises(InputError, match=message):
            load(path, COKE / "problem.pddl", COKE / "plan")


def test_deep_nesting_does_not_crash() -> None:
    deep = "(define (domain d) (:predicates " + "(" * 100_000 + ")" * 100_000 + "))"
    with pytest.raises(PDDLSyntaxError):
        load(deep, COKE_PROBLEM, "(Serve coke)")


def test_liberties_of_plan_explainer_files_are_warnings() -> None:
    domain = """(define (domain lab)
      (:predicates (at ?r ?p) (open))
      (:action Move :parameters (?from ?to)
        :precondition (and (at robot ?from) (open))
        :effect (and (not (at robot ?from)) (at robot ?to))))"""
    problem = "(define (problem p) (:domain lab) (:objects robot office lab) (:goal (at robot lab)))"
    loaded = load(domain, problem, "")
    assert len(loaded.warnings) == 3
    assert "has no :requirements" in loaded.warnings[0]
    assert "has no :init section" in loaded.warnings[1]
    assert "uses 'robot' as a constant, but only the problem declares it" in loaded.warnings[2]
    assert loaded.task.init == frozenset()
    # declared nowhere: an untyped object, with one warning at the first use
    loaded = load(domain, problem.replace("robot office", "office"), "")
    assert loaded.warnings[2] == ("<domain>:4:32: 'robot' is declared nowhere (neither a domain "
                                  "constant nor a problem object); reading it as an untyped object")
    assert len(loaded.warnings) == 3


def _domain_with(types: str) -> str:
    return f"(define (domain d) (:requirements :typing) (:types {types}) (:predicates (p)))"


@pytest.mark.parametrize(
    ("types", "message"),
    [
        ("a - a", r"<domain>:1:52: type cycle a - a:"),
        ("a - b B - A", r"<domain>:1:52: type cycle a - B - a:"),
        ("top a - object b - (either a c) c - d d - b", r"<domain>:1:67: type cycle b - c - d - b:"),
    ],
)
def test_type_cycles_are_refused(types: str, message: str) -> None:
    with pytest.raises(PDDLSemanticError, match=message):
        load(_domain_with(types), "(define (problem p) (:domain d) (:goal (and)))", "")


def test_a_type_below_two_others_is_no_cycle() -> None:
    domain = load(_domain_with("a b - object c - (either a b) d - c"),
                  "(define (problem p) (:domain d) (:goal (and)))", "").domain
    assert domain.is_subtype("d", "b") and not domain.is_subtype("a", "d")


def test_a_parameter_named_twice_in_a_predicate_is_a_warning() -> None:
    # IPC 1998 logistics declares (in ?obj ?obj): read it, but say so
    domain = "(define (domain d) (:requirements :strips) (:predicates (in ?obj ?OBJ)))"
    loaded = load(domain, "(define (problem p) (:domain d) (:init) (:goal (and)))", "")
    assert loaded.warnings == ("<domain>:1:66: predicate 'in' names parameter '?OBJ' twice "
                               "(first at <domain>:1:61); only positions count in a declaration, "
                               "so it is read as it is",)


def test_a_constant_declared_again_as_an_object_of_the_same_type_is_a_warning() -> None:
    domain = COKE_DOMAIN.replace("(:types drink)", "(:types drink) (:constants coke - drink)")
    loaded = load(domain, COKE_PROBLEM, COKE / "plan")
    assert loaded.warnings == ("<problem>:4:13: 'coke' is a domain constant (at <domain>:5:30) "
                               "and is declared again as an object; reading them as one",)
    assert loaded.task == load(COKE_DOMAIN, COKE_PROBLEM, COKE / "plan").task


@pytest.mark.parametrize(
    "declares", ["(:functions (total-cost) - number)", "(:requirements :strips :action-costs)"]
)
def test_numeric_init_facts_are_ignored_where_the_domain_declares_functions(declares: str) -> None:
    domain = f"(define (domain d) {declares} (:predicates (p)))"
    problem = "(define (problem q) (:domain d) (:init (p) (= (total-cost) 0)) (:goal (p)))"
    assert load(domain, problem, "").task.goal


def test_a_numeric_init_fact_needs_functions() -> None:
    domain = "(define (domain d) (:requirements :strips) (:predicates (p)))"
    problem = "(define (problem q) (:domain d) (:init (p) (= (cost) 0)) (:goal (p)))"
    with pytest.raises(PDDLSemanticError, match=r"^<problem>:1:44: '\(= \(cost\) \.\.\.\)' in "
                                                r":init gives a function a value, but the domain "
                                                r"declares neither :functions nor :action-costs$"):
        load(domain, problem, "")


@pytest.mark.parametrize("key", [":parameters ()", ":precondition (p)", ":effect (p)"])
def test_an_action_key_given_twice_is_refused(key: str) -> None:
    domain = f"(define (domain d) (:predicates (p)) (:action a {key} {key}))"
    with pytest.raises(PDDLSyntaxError, match=rf"action 'a': '{key.split()[0]}' is given twice "
                                              r"\(first at <domain>:1:49\)"):
        load(domain, "(define (problem q) (:domain d) (:goal (and)))", "")


def test_an_undeclared_feature_is_one_warning_line_on_the_cli(tmp_path) -> None:
    domain = tmp_path / "domain.pddl"
    domain.write_text(COKE_DOMAIN.replace(":strips :negative-preconditions :typing",
                                          ":strips :typing"))
    result = run_cli("explain", str(domain), str(COKE / "problem.pddl"), str(COKE / "plan"))
    assert result.returncode == 0, result.stderr
    assert result.stderr == (
        f"aspexplain: warning: {domain}:17:19: negative precondition ('not') without "
        ":negative-preconditions in :requirements; aspexplain reads it, other tools refuse such "
        "files\n"
    )


FEATURES_DOMAIN = """(define (domain d) (:requirements :strips)
  (:types thing)
  (:predicates (p ?x - thing) (q))
  (:action a :parameters (?x ?y - thing) :precondition (and (q) (not (= ?x ?y))) :effect (q)))"""
FEATURES_PROBLEM = """(define (problem p) (:domain d) (:objects t u - thing) (:init)
  (:goal (and (q) (not (p t)))))"""


@pytest.mark.parametrize(
    ("requirements", "expected"),
    [
        (":strips", ["<domain>:2:3: typing (':types') without :typing",
                     "<domain>:4:65: negative precondition ('not') without :negative-preconditions",
                     "<domain>:4:70: equality ('=') without :equality"]),
        (":typing :equality", ["<domain>:4:65: negative precondition ('not') without "
                               ":negative-preconditions"]),
        (":adl", []),  # :adl implies :typing, :negative-preconditions and :equality
        (":strips :typing :negative-preconditions :equality", []),
    ],
)
def test_features_used_but_not_declared_are_warned_once(requirements: str,
                                                        expected: list[str]) -> None:
    domain = FEATURES_DOMAIN.replace(":strips", requirements, 1)
    warnings = load(domain, FEATURES_PROBLEM, "").warnings
    assert [w.split(" in :requirements;")[0] for w in warnings] == expected
    assert all(w.endswith("; aspexplain reads it, other tools refuse such files")
               for w in warnings)


def test_a_negative_goal_is_warned_in_the_problem_unless_it_declares_negation() -> None:
    domain = FEATURES_DOMAIN.replace(":strips", ":typing :equality").replace(
        "(and (q) (not (= ?x ?y)))", "(q)")
    assert load(domain, FEATURES_PROBLEM, "").warnings == (
        "<problem>:2:19: negative goal ('not') without :negative-preconditions in "
        ":requirements; aspexplain reads it, other tools refuse such files",
    )
    problem = FEATURES_PROBLEM.replace("(:init)",
                                       "(:requirements :negative-preconditions) (:init)")
    assert load(domain, problem, "").warnings == ()


def test_without_requirements_one_warning_covers_every_feature() -> None:
    domain = FEATURES_DOMAIN.replace("(:requirements :strips)", "")
    warnings = load(domain, FEATURES_PROBLEM, "").warnings
    assert len(warnings) == 1
    assert "has no :requirements" in warnings[0]


PROXEMICS = DATA / "proxemics-undeclared-goal"


def test_plan_explainers_proxemics_example_gives_its_links() -> None:
    # existenzquantor/plan-explainer's pddl/proxemics_*.pddl, rewritten: `goal` is declared
    # nowhere; that tool gives exactly these links, and aspexplain once stopped at 'goal'
    result = run_cli("explain", str(PROXEMICS), "--format", "json")
    assert result.returncode == 0, result.stderr
    links = {(link["type"], link["producer"], link["fact"], link["consumer"])
             for link in json.loads(result.stdout)["links"]}
    assert links == {
        ("D", "init", "(not (at goal))", 0),
        ("D", 0, "(not (noViolation))", 1),
        ("E", 0, "(at goal)", "goal"),
        ("E", 1, "(noViolation)", "goal"),
    }
    domain = PROXEMICS / "domain.pddl"
    assert result.stderr.splitlines() == [
        f"aspexplain: warning: {domain}:4:17: domain 'Proxemics' has no :requirements; reading "
        "it with every supported feature (negation, typing, equality)",
        f"aspexplain: warning: {domain}:10:22: 'goal' is declared nowhere (neither a domain "
        "constant nor a problem object); reading it as an untyped object",
    ]


def test_plan_explainers_second_proxemics_example_gives_its_links() -> None:
    # proxemics2: the violation is a fact of its own, and the goal negates it
    domain = (PROXEMICS / "domain.pddl").read_text().replace("(noViolation)", "(violation)")
    domain = domain.replace("(not (violation))", "(VIOLATION)").replace(
        ":effect (violation)", ":effect (not (violation))")
    problem = """(define (problem ProxemicsProblem) (:domain Proxemics) (:objects goal-destination)
      (:goal (and (at goal) (not (violation)))))"""
    explanation = aspexplain.explain(domain, problem, "(PassCloseBy);(SaySorry)")
    assert {(link.kind, link.producer, link.fact, link.consumer)
            for link in explanation.links} == {
        ("D", aspexplain.INIT, "(not (at goal))", 0),
        ("D", 0, "(violation)", 1),
        ("E", 0, "(at goal)", aspexplain.GOAL),
        ("E", 1, "(not (violation))", aspexplain.GOAL),
    }


# The reader keeps a list of names only as a span of the text and reads :init facts from their
# strings; a comment inside a section makes it take the general path, node by node. Both must say
# the same, at the same file:line:col.
INIT_CASES = [
    "(inFridge coke)\r\n   (inFridge Pepsi) (inFridge coke)",
    "(inFridge coke) (served sprite)\n(inFridge Fanta) (served SPRITE)",
    "(inFridge coke)\n  (fridgeOpen coke)",
    "(inFridge coke)\n  (inFridge)",
    "(inFridge coke) (inFridge ?x)",
    "(inFridge coke)\n ()",
    "(inFridge coke) (not (inFridge coke)) (or (served coke))",
    "(inFridge coke) (= coke coke)",
    "(inFridge coke) ((inFridge) coke)",
    "(INFRIDGE COKE) (inFridge coke)\r(served Coke)",
    "(inFridge coke) inFridge",
]


def _read_init(init: str) -> tuple[str, ...] | str:
    problem = COKE_PROBLEM.replace("(:init (inFridge coke))", f"(:init {init})")
    try:
        loaded = load(COKE_DOMAIN, problem, "(Serve coke);(RefillFridge coke)")
    except aspexplain.AspexplainError as error:
        return f"{type(error).__name__}: {error}"
    return (*loaded.warnings, *sorted(map(str, loaded.task.init)))


@pytest.mark.parametrize("init", INIT_CASES)
def test_init_reads_alike_on_the_fast_and_the_general_path(init: str) -> None:
    fast = _read_init(init)
    # the comment goes at the end of the last line, so no place before it moves
    general = _read_init(init + " ; a comment\n")
    assert fast == general


def test_places_in_a_long_init_are_exact() -> None:
    facts = "".join(f"(inFridge c{i})\n" if i % 3 else f"(inFridge c{i}) \r\n" for i in range(300))
    problem = COKE_PROBLEM.replace("(:init (inFridge coke))", f"(:init\n{facts}(inFridge ?x))")
    line = 6 + 300  # (:init is line 5
    with pytest.raises(PDDLSyntaxError) as error:
        load(COKE_DOMAIN, problem, "(Serve coke)")
    assert str(error.value) == f"<problem>:{line}:11: variable '?x' in a ground atom"
    warnings = load(COKE_DOMAIN, problem.replace("(inFridge ?x)", ""), "(Serve coke)").warnings
    assert warnings[0].startswith("<problem>:6:11: 'c0' is declared nowhere")
    assert warnings[-1].startswith(f"<problem>:{line - 1}:11: 'c299' is declared nowhere")


def test_a_problem_over_the_old_limit_of_20_mb_is_read(tmp_path) -> None:
    problem = tmp_path / "problem.pddl"
    with problem.open("wb") as out:
        out.truncate(30 * 2**20)  # sparse zeros: refused as binary, after the size check
    result = run_cli("validate", str(COKE / "domain.pddl"), str(problem), str(COKE / "plan"))
    assert result.returncode == 2
    assert result.stderr == f"aspexplain: {problem}: is a binary file, expected text\n"


@given(st.lists(st.sampled_from(["ab", "(", ")", " ", "\n", "\r", "\r\n", "\f", ";c"]),
                max_size=40), st.randoms(use_true_random=False))
def test_places_are_counted_as_a_scan_from_the_start_would(pieces: list[str], random) -> None:
    text = "".join(pieces)
    source = Source(text, "f")
    offsets = [i for i, c in enumerate(text) if c in "ab();"]
    random.shuffle(offsets)
    for offset in offsets:
        before = text[:offset]
        line = 1 + before.count("\n") + before.count("\r") - before.count("\r\n")
        column = offset - max(before.rfind("\n"), before.rfind("\r"))
        assert source.line_column(offset) == (line, column)

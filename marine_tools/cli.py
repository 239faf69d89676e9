"""``marine``: one command family for every vehicle (docs/TOOLS.md).

    marine run SCENARIO        lock-step (one process per node), --composed, --realtime or --in-process
    marine eval RUN...         metrics of bags (or of scenarios run in process) beside the paper's tables
    marine report VEHICLE      the paper's tables of a vehicle, ours beside the paper's
    marine compare RUN...      any runs of one vehicle side by side
    marine campaign FILE       a Monte-Carlo campaign on the Dask engine
    marine tune VEHICLE        a GA gain search on the campaign engine
    marine replay BAG          every node fed its recorded inputs, outputs compared bit for bit
    marine play BAG            republish a bag with /clock and its recorded QoS
    marine bag check BAG       validate CRCs, footer and metadata counts
    marine bag recover BAG     rewrite a damaged bag from its readable chunks

The same flag means the same everywhere: ``--out DIR`` is where every output of the verb goes (files,
plots, bags; default under ``out/``, never the current directory), ``--workers N`` the worker processes,
``--set SECTION.NAME=VALUE`` a scenario parameter (YAML value), ``--duration S`` the plant's run length.
A RUN is a bag directory or a scenario name (run in process).  A user error (unknown scenario, vehicle,
bag or parameter) is one line naming the problem and the fix, and exit code 2; ``--help`` and
``--version`` work on every verb.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, NoReturn

import yaml

from marine_msgs_py.build_info import version_line
from marine_msgs_py.errors import MarineError, ParameterError
from marine_msgs_py.executables import missing_ros
from marine_msgs_py.registry import get_vehicle, known_vehicles, resolve

__all__ = ["LEGACY", "main"]

#: Where outputs go when --out is not given.
OUT = Path("out")


class _Version(argparse.Action):
    """``--version``: the version line unwrapped (argparse's own action wraps it to the terminal)."""

    def __init__(self, option_strings: Sequence[str], dest: str = argparse.SUPPRESS, **kwargs: Any) -> None:
        super().__init__(option_strings, dest, nargs=0, help="print the version and the compiled modules, and exit")

    def __call__(self, parser: argparse.ArgumentParser, *args: Any) -> None:
        print(version_line(parser.prog))
        parser.exit()


class _Parser(argparse.ArgumentParser):
    """argparse with ``--version`` on every verb and one-line usage errors (exit 2)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.add_argument("--version", action=_Version)

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message} (see '{self.prog} --help')\n")


# --- shared arguments ------------------------------------------------------------------------------

def _add_out(p: argparse.ArgumentParser, default: str) -> None:
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help=f"where every output of this command goes (default: {default})")


def _add_sets(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="SECTION.NAME=VALUE",
                   help="set a scenario parameter (YAML value), repeatable, e.g. plant.duration=60")
    p.add_argument("--duration", type=float, default=None, metavar="S", help="the plant's run length (s)")


def _add_workers(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=int, default=None, metavar="N", help="worker processes (default: one per core)")


def parse_sets(items: Sequence[str]) -> dict[str, dict[str, Any]]:
    """``--set SECTION.NAME=VALUE`` items -> ``{section: {name: value}}`` (ParameterError naming a malformed one)."""
    out: dict[str, dict[str, Any]] = {}
    for item in items:
        path, sep, value = item.partition("=")
        section, dot, name = path.partition(".")
        if not sep or not dot or not section or not name:
            msg = f"--set {item!r} must read SECTION.NAME=VALUE (e.g. plant.duration=60)"
            raise ParameterError(msg)
        try:
            out.setdefault(section, {})[name] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            msg = f"--set {item!r}: the value is not YAML ({exc})"
            raise ParameterError(msg) from None
    return out


def _scenario(name: str, sets: Sequence[str], duration: float | None) -> Any:
    from marine_tools.scenario import load_scenario

    scenario = load_scenario(name)
    changes = parse_sets(sets)
    if duration is not None:
        changes.setdefault(scenario.spec.role("plant").section, {})["duration"] = float(duration)
    return scenario.with_overrides(changes) if changes else scenario


def _is_bag(path: Path) -> bool:
    return path.is_dir() and (any(path.glob("*.mcap")) or (path / "metadata.yaml").is_file()) or \
        (path.is_file() and path.suffix == ".mcap")


def resolve_runs(runs: Sequence[str]) -> list[tuple[str, Path | None]]:
    """Each RUN as (its text, the bag path or None for a scenario name); every RUN is checked before any
    work: ParameterError naming a RUN that is neither a bag nor a scenario, and the command that makes it."""
    from marine_tools.scenario import known_scenarios

    scenarios = known_scenarios()
    out: list[tuple[str, Path | None]] = []
    for run in runs:
        path = Path(run)
        if _is_bag(path):
            out.append((run, path))
        elif run in scenarios or (path.is_file() and path.suffix == ".yaml"):
            out.append((run, None))
        else:
            guess = path.name if path.name in scenarios else "SCENARIO"
            msg = (f"{run!r} is neither a bag nor a scenario: record it with 'marine run {guess} --out {run}', "
                   f"or name a scenario (one of {sorted(scenarios)})")
            raise ParameterError(msg)
    return out


def _records(runs: Sequence[tuple[str, Path | None]], args: argparse.Namespace, *, workers: int | None = None,
             read: Mapping[str, Any] | None = None) -> list[Any]:
    """The RunRecord of every resolved run: bags read (a fleet's: each member's), scenarios run in process (in
    parallel with ``workers``)."""
    todo = [(text, _scenario(text, args.sets, args.duration)) for text, path in runs if path is None]
    ran = dict(zip((t for t, _ in todo), _run_all([s for _, s in todo], workers)))
    out = []
    for text, path in runs:
        out += _bag_records(path, read) if path is not None else [ran[text]]
    return out


def _bag_records(path: Path, read: Mapping[str, Any] | None) -> list[Any]:
    """The record of a bag; of a fleet's bag (docs/FLEETS.md), one record per member."""
    from marine_bags import BagReader
    from marine_tools.fleet import fleet_of_bag
    from marine_tools.fleet_run import fleet_record_from_bag, member_record
    from marine_tools.record import record_from_bag

    with BagReader(path) as reader:
        fleet = fleet_of_bag(reader) if reader.custom_data.get("marine.scenario") else None
    if fleet is None:
        return [record_from_bag(path, **(read or {}))]
    record = fleet_record_from_bag(path, fleet)
    return [member_record(record, fleet, m.namespace) for m in fleet.members]


def _run_one(scenario: Any) -> Any:
    from marine_tools.chain import StageTimes
    from marine_tools.runner import run_scenario
    return run_scenario(scenario, times=StageTimes())


def _run_all(scenarios: Sequence[Any], workers: int | None) -> list[Any]:
    if not scenarios:
        return []
    if workers is None or workers <= 1 or len(scenarios) == 1:
        return [_run_one(s) for s in scenarios]
    from concurrent.futures import ProcessPoolExecutor
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_run_one, scenarios))


# --- verbs ----------------------------------------------------------------------------------------

def _run_fleet(args: argparse.Namespace) -> int:
    """``marine run FLEET``: a fleet of docs/FLEETS.md, lock-step nodes or in process."""
    from marine_tools.fleet import load_fleet

    if args.composed or args.realtime:
        msg = "a fleet runs lock-step, one process per node (--composed and --realtime are for one vehicle)"
        raise ParameterError(msg)
    fleet = load_fleet(args.scenario)
    changes = parse_sets(args.sets)
    if args.duration is not None:
        for m in fleet.members:
            changes.setdefault(m.section(m.scenario.spec.role("plant").section), {})["duration"] = float(args.duration)
    if changes:
        fleet = fleet.with_overrides(changes)
    if args.in_process:
        from marine_tools.evaluate import evaluate_record, format_result
        from marine_tools.fleet_run import FleetRun, member_record
        start = time.perf_counter()
        record = FleetRun(fleet).run()
        wall = time.perf_counter() - start
        for member in fleet.members:
            print(format_result(evaluate_record(member_record(record, fleet, member.namespace))))
        steps = len(record.stamps(fleet.members[0].topic(_primary_output(fleet))))
        print(f"in process: {len(fleet.members)} vehicles, {steps} steps in {wall:.2f} s wall, "
              f"{wall / steps * 1e6:.1f} us per step")
        return 0
    from marine_tools.launcher import run_fleet
    out = args.out or OUT / "runs" / f"{fleet.name}-{time.strftime('%Y%m%dT%H%M%SZ', time.gmtime())}"
    result = run_fleet(fleet, bag_dir=out, domain_id=args.domain_id, log_dir=args.log_dir)
    print(f"marine run: {'ok' if result.returncode == 0 else 'FAILED'} in {result.wall_time:.1f} s wall; "
          f"node logs in {result.log_dir}; bag {result.bag_dir}", file=sys.stderr)
    if result.failures:
        print(result.explain(), file=sys.stderr)
    return result.returncode


def _primary_output(fleet: Any) -> str:
    """The primary output of the fleet's first member's plant (``odom``, ``joint_states``)."""
    from marine_tools.components import build_components
    return build_components(fleet.members[0].scenario)[1].primary_output


def _run(args: argparse.Namespace) -> int:
    from marine_tools.fleet import is_fleet

    if is_fleet(args.scenario):
        return _run_fleet(args)
    scenario = _scenario(args.scenario, args.sets, args.duration)
    if args.in_process:
        from marine_tools.evaluate import evaluate_record, format_result, write_plots
        start = time.perf_counter()
        record = _run_one(scenario)
        wall = time.perf_counter() - start
        evaluated = evaluate_record(record)
        print(format_result(evaluated))
        steps = len(record.series(record.primary_topic).stamps)
        print(f"in process: {steps} steps in {wall:.2f} s wall, {wall / steps * 1e6:.1f} us per step")
        if args.out is not None:
            for path in write_plots(evaluated, args.out):
                print(f"wrote {path}")
        return 0
    from marine_tools.launcher import run_scenario
    out = args.out or OUT / "runs" / f"{scenario.name}-{time.strftime('%Y%m%dT%H%M%SZ', time.gmtime())}"
    result = run_scenario(scenario, bag_dir=out, realtime=args.realtime, composed=args.composed,
                          domain_id=args.domain_id, log_dir=args.log_dir)
    print(f"marine run: {'ok' if result.returncode == 0 else 'FAILED'} in {result.wall_time:.1f} s wall; "
          f"node logs in {result.log_dir}; bag {result.bag_dir}", file=sys.stderr)
    if result.failures:
        print(result.explain(), file=sys.stderr)
    return result.returncode


def _read_options(args: argparse.Namespace) -> dict[str, Any]:
    topic_map = {}
    for item in args.topic_map:
        old, sep, new = item.partition("=")
        if not sep or not old or not new:
            msg = f"--topic-map {item!r}: expected OLD=NEW"
            raise ParameterError(msg)
        topic_map[old] = new
    return {"vehicle": args.vehicle, "scenario": args.scenario, "topic_map": topic_map,
            "frames": tuple(args.frames) if args.frames else None, "allow_truncated": args.allow_truncated}


def _eval(args: argparse.Namespace) -> int:
    from marine_tools.evaluate import evaluate_record, format_result, write_csv, write_markdown, write_plots
    runs = resolve_runs(args.runs)
    out = args.out or OUT / "eval"
    window = tuple(args.window) if args.window else None
    records = _records(runs, args, workers=args.workers, read=_read_options(args))
    results = []
    for record in records:
        result = evaluate_record(record, window=window, band=args.band, tail=args.tail)
        results.append(result)
        print(format_result(result))
        for path in write_plots(result, out):
            print(f"   wrote {path}")
    write_csv(results, out / "results.csv")
    write_markdown(results, out / "results.md")
    print(f"wrote {out / 'results.csv'} and {out / 'results.md'}")
    return 0


def _report(args: argparse.Namespace) -> int:
    vehicle = get_vehicle(args.vehicle)
    if not vehicle.report:
        msg = f"vehicle {vehicle.name!r} has no paper report (vehicles with one: {_with('report')})"
        raise ParameterError(msg)
    runs = resolve_runs(args.runs)
    given = dict(zip(_columns_of(vehicle, [t for t, _ in runs], args), runs))
    missing = [(col, (scenario, None)) for col, scenario in vehicle.paper_runs.items() if col not in given]
    ordered = [(col, given.get(col) or dict(missing)[col]) for col in vehicle.paper_runs]
    ordered += [(col, run) for col, run in given.items() if col not in vehicle.paper_runs]
    records = _records([run for _, run in ordered], args, workers=args.workers)
    out = args.out or OUT / "report" / vehicle.name
    print(resolve(vehicle.report)(dict(zip([c for c, _ in ordered], records)), out=out))
    return 0


def _columns_of(vehicle: Any, runs: Sequence[str], args: argparse.Namespace) -> list[str]:
    """The paper column of each RUN: the column whose scenario the run is (a bag's stored scenario)."""
    from marine_bags import BagReader
    columns = {scenario: col for col, scenario in vehicle.paper_runs.items()}
    out = []
    for run in runs:
        name = run
        if _is_bag(Path(run)):
            with BagReader(run) as reader:
                name = reader.custom_data.get("marine.scenario_name", Path(run).name)
        out.append(columns.get(name, name))
    return out


def _with(hook: str) -> list[str]:
    return [name for name in known_vehicles() if getattr(get_vehicle(name), hook)]


def _compare(args: argparse.Namespace) -> int:
    from marine_tools.compare import compare
    runs = resolve_runs(args.runs)
    records = _records(runs, args, workers=args.workers)
    out = args.out or OUT / "compare"
    print(compare(records, labels=[t for t, _ in runs], out=out, window=tuple(args.window) if args.window else None))
    return 0


def _campaign(args: argparse.Namespace) -> int:
    from marine_tools.campaign.cli import parse_window, run_campaign
    from marine_tools.campaign.spec import load_campaign
    fixed = {f"{section}.{name}": value for section, values in parse_sets(args.sets).items()
             for name, value in values.items()}
    spec = load_campaign(args.campaign, extra_set=fixed, window=parse_window(args.window))
    if args.runs is not None and args.runs < 1:
        msg = f"--runs {args.runs} must be >= 1"
        raise ParameterError(msg)
    out = args.out or OUT / "campaigns" / spec.name
    outcome = run_campaign(spec, out=out, runs=args.runs, scheduler=args.scheduler, workers=args.workers,
                           plots=not args.no_plots, retry_errors=args.retry_errors)
    print((outcome.out / "summary.txt").read_text(), end="")
    return 0


def _tune(args: argparse.Namespace) -> int:
    from marine_tools.campaign.tune import tune
    out = args.out or OUT / "tune" / args.vehicle
    print(tune(args.vehicle, method=args.method, scenario=args.scenario, population=args.population,
               generations=args.generations, seed=args.seed, workers=args.workers, scheduler=args.scheduler,
               out=out, serial=args.serial))
    return 0


def _replay(args: argparse.Namespace) -> int:
    from marine_bags import BagReader
    from marine_tools.replay import nodes_to_replay, parse_param, replay_node
    params = dict(parse_param(p) for p in args.param)
    code = 0
    with BagReader(args.bag) as reader:
        for name in nodes_to_replay(reader, args.node or ["all"]):
            result = replay_node(reader, name, tolerance=args.tolerance, params=params)
            print(result.summary())
            code = code or (0 if result.ok else 1)
    return code


def _play(args: argparse.Namespace) -> int:
    from marine_tools.play import parse_map, play_bag
    result = play_bag(args.bag, rate=args.rate, topics=args.topics, exclude=args.exclude,
                      topic_map=parse_map(args.topic_map), clock=not args.no_clock, qos_depth=args.qos_depth,
                      wait_for=args.wait_for, delay=args.delay, wait_ready=args.wait_ready)
    topics = ", ".join(f"{t} {n}" for t, n in sorted(result.per_topic.items()))
    print(f"marine play: {result.messages} messages in {result.wall_time:.2f} s wall (sim/wall {result.rate:.2f}x): "
          f"{topics}" + (f"; /clock generated {result.clock_generated}" if result.clock_generated else ""),
          file=sys.stderr)
    return 0


def _bag_check(args: argparse.Namespace) -> int:
    from marine_bags import BagError, check_bag
    if not Path(args.bag).exists():
        check_bag(args.bag)             # no such bag: a user error (exit 2)
    try:
        print(check_bag(args.bag).summary())
    except BagError as exc:             # a bag that is there but not intact: exit 1, as --help says
        print(f"marine bag check: {exc}", file=sys.stderr)
        return 1
    return 0


def _bag_recover(args: argparse.Namespace) -> int:
    from marine_bags import check_bag
    from marine_bags.recover import recover_bag
    report = recover_bag(args.bag, backup=not args.no_backup, force=args.force)
    print(report.summary())
    check_bag(args.bag)
    return 0


# --- the parser -----------------------------------------------------------------------------------

def _read_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--vehicle", choices=known_vehicles(), default=None,
                   help="the vehicle of bags that record none (other stacks' bags); default: the bag's")
    p.add_argument("--scenario", default=None, help="scenario whose channels read a bag that stores none")
    p.add_argument("--topic-map", nargs="+", default=[], metavar="OLD=NEW", help="rename topics of other stacks")
    p.add_argument("--frames", nargs=2, default=None, metavar=("WORLD", "BODY"),
                   help="frame ids of a bag from another stack (default: the scenario's)")
    p.add_argument("--allow-truncated", action="store_true", help="read the readable part of a truncated bag")


def build_parser() -> argparse.ArgumentParser:
    """The ``marine`` parser with every verb."""
    top = _Parser(prog="marine", description=__doc__.split("\n\n")[0],
                  formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    verbs = top.add_subparsers(dest="verb", metavar="VERB", parser_class=_Parser)
    verbs.required = True

    p = verbs.add_parser("run", help="run a scenario: lock-step nodes (default), composed, real time or in process")
    p.add_argument("scenario", help="scenario name (scenarios/<vehicle>/<name>.yaml), fleet name (fleets/) or file")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--composed", action="store_true", help="lock-step, every node in one process")
    mode.add_argument("--realtime", action="store_true", help="the plant on a wall timer, watchdogs on")
    mode.add_argument("--in-process", action="store_true", help="the same cores without DDS, then its metrics")
    _add_sets(p)
    _add_out(p, "out/runs/<scenario>-<UTC time> (the bag; in process: the plots, if given)")
    p.add_argument("--log-dir", type=Path, default=None, help="where each node's log goes (default: a temp folder)")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID (default: the environment's or unique)")
    p.set_defaults(func=_run)

    p = verbs.add_parser("eval", help="metrics of runs beside the paper's tables")
    p.add_argument("runs", nargs="+", metavar="RUN", help="bag directory, or scenario name (run in process)")
    p.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"),
                   help="steady-state window of MAE/VAR (s); default: the paper's for the run's scenario")
    p.add_argument("--band", type=float, default=0.05, help="convergence band |e| <= BAND (default 0.05)")
    p.add_argument("--tail", type=float, default=10.0, help="steady-state error over the last TAIL s (default 10)")
    _read_arguments(p)
    _add_sets(p)
    _add_workers(p)
    _add_out(p, "out/eval (plots, results.csv, results.md)")
    p.set_defaults(func=_eval)

    p = verbs.add_parser("report", help="a vehicle's paper tables, ours beside the paper's")
    p.add_argument("vehicle", choices=known_vehicles())
    p.add_argument("runs", nargs="*", metavar="RUN",
                   help="bags or scenarios for the paper's columns (default: its scenarios, run in process)")
    _add_sets(p)
    _add_workers(p)
    _add_out(p, "out/report/<vehicle>")
    p.set_defaults(func=_report)

    p = verbs.add_parser("compare", help="runs of one vehicle side by side")
    p.add_argument("runs", nargs="+", metavar="RUN", help="bag directory, or scenario name (run in process)")
    p.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"), help="steady-state window (s)")
    _add_sets(p)
    _add_workers(p)
    _add_out(p, "out/compare (table.md, one plot per error channel)")
    p.set_defaults(func=_compare)

    p = verbs.add_parser("campaign", help="a Monte-Carlo campaign on the Dask engine")
    p.add_argument("campaign", type=Path, help="campaign YAML file (campaigns/*.yaml)")
    p.add_argument("--runs", type=int, default=None, help="run only the campaign's first N runs")
    p.add_argument("--scheduler", default=None, help="address of a running Dask scheduler, tcp://HOST:PORT")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="SECTION.NAME=VALUE",
                   help="extra fixed parameter of every run (YAML value), e.g. plant.duration=60")
    p.add_argument("--window", nargs=2, metavar=("T0", "T1"), default=None,
                   help="error metrics over T0 <= t <= T1 s (T1 'end': to the end)")
    p.add_argument("--retry-errors", action="store_true", help="run again the runs whose row is an error")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    _add_workers(p)
    _add_out(p, "out/campaigns/<name>")
    p.set_defaults(func=_campaign)

    p = verbs.add_parser("tune", help="a GA gain search on the campaign engine")
    p.add_argument("vehicle", choices=known_vehicles())
    p.add_argument("--method", default=None, help="the controller method to tune (default: the spec's first)")
    p.add_argument("--scenario", default=None, help="the scenario to start from (default: the method's)")
    p.add_argument("--population", type=int, default=16)
    p.add_argument("--generations", type=int, default=4)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scheduler", default=None, help="address of a running Dask scheduler, tcp://HOST:PORT")
    p.add_argument("--serial", action="store_true", help="evaluate in this process, without the engine")
    _add_workers(p)
    _add_out(p, "out/tune/<vehicle>")
    p.set_defaults(func=_tune)

    p = verbs.add_parser("replay", help="feed every node its recorded inputs, compare its outputs bit for bit")
    p.add_argument("bag")
    p.add_argument("--node", action="append", default=None, help="node to replay (default: all), repeatable")
    p.add_argument("--tolerance", type=float, default=0.0,
                   help="|actual - expected| <= T * max(1, |expected|) (default 0: bit-exact)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="override one parameter of the replayed node (YAML value); repeatable")
    p.set_defaults(func=_replay)

    p = verbs.add_parser("play", help="republish a bag with /clock and its recorded QoS")
    p.add_argument("bag")
    p.add_argument("--rate", type=float, default=1.0, help="sim seconds per wall second (default 1)")
    p.add_argument("--topics", nargs="+", default=None, help="only these topics")
    p.add_argument("--exclude", nargs="+", default=[], help="leave these topics out")
    p.add_argument("--topic-map", nargs="+", default=[], metavar="OLD=NEW", help="publish OLD as NEW")
    p.add_argument("--no-clock", action="store_true", help="do not generate /clock when the bag's is not played")
    p.add_argument("--qos-depth", type=int, default=None, help="keep-last depth of every publisher")
    p.add_argument("--wait-for", nargs="+", default=[], metavar="TOPIC", help="start when these have a subscriber")
    p.add_argument("--wait-ready", nargs="+", default=[], metavar="NODE", help="start when these nodes are ready")
    p.add_argument("--delay", type=float, default=0.0, help="wall seconds before the first message")
    p.set_defaults(func=_play)

    p = verbs.add_parser("bag", help="check or recover a bag")
    bag = p.add_subparsers(dest="bag_verb", metavar="check|recover", parser_class=_Parser)
    bag.required = True
    q = bag.add_parser("check", help="validate CRCs, footer and metadata counts (exit 1 if not intact)")
    q.add_argument("bag")
    q.set_defaults(func=_bag_check)
    q = bag.add_parser("recover", help="rewrite a crashed or damaged bag from its readable chunks")
    q.add_argument("bag")
    q.add_argument("--no-backup", action="store_true", help="do not keep the damaged file as .mcap.orig")
    q.add_argument("--force", action="store_true", help="rewrite even a bag that validates")
    q.set_defaults(func=_bag_recover)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    """Console script ``marine``."""
    parser = build_parser()
    args = parser.parse_args(None if argv is None else list(argv))
    verb = " ".join(v for v in (args.verb, getattr(args, "bag_verb", None)) if v)
    problem = missing_ros()
    if problem is not None:
        print(f"marine {verb}: {problem}", file=sys.stderr)
        return 2
    try:
        code: int = args.func(args)
    except (MarineError, OSError) as exc:
        text = f"{exc.strerror}: {exc.filename}" if isinstance(exc, OSError) and exc.filename else str(exc)
        print(f"marine {verb}: {text}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return code


class _Legacy:
    """The console scripts of the old names (``marine-eval`` = ``marine eval``), kept for one release."""

    def __getattr__(self, verb: str) -> Callable[[], int]:
        if verb.startswith("_"):
            raise AttributeError(verb)
        words = verb.split("_")

        def alias() -> int:
            return main([*words, *sys.argv[1:]])
        return alias


#: ``LEGACY.<verb>`` is the ``main`` of the old command ``marine-<verb>`` (pyproject.toml).
LEGACY = _Legacy()


if __name__ == "__main__":   # python -m marine_tools.cli (scripts/setup.sh)
    raise SystemExit(main())

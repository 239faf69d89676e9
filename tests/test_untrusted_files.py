"""Damaged or hostile inputs end in one clear error, with bounded memory, and write nothing outside --out
(marine_msgs_py/untrusted.py; docs/TOOLS.md, "Untrusted inputs"; docs/BAGS.md, "Reading").

Every hostile input runs under tracemalloc with a generous bound on the peak of Python allocations: a
YAML anchor bomb expanded, a 4 GiB chunk decompressed or a whole oversized file read would break it.
"""

from __future__ import annotations

import shutil
import struct
import tracemalloc
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
import zstandard
from mcap.data_stream import RecordBuilder
from mcap.records import Chunk, DataEnd, Footer, Header
from mcap.writer import CompressionType, Writer

from controller_nodes.fuzzy_pid import load_rule_base
from marine_bags import BagError, BagReader, check_bag, recover_bag
from marine_bags.mcap_scan import MAGIC, MAX_CHUNK_BYTES, scan_mcap
from marine_msgs_py.errors import MarineError, ParameterError
from marine_msgs_py.untrusted import MAX_TEXT_BYTES, MAX_YAML_DEPTH, load_untrusted_yaml
from marine_tools.campaign.spec import load_campaign
from marine_tools.cli import main as marine_main
from marine_tools.record import record_from_bag
from marine_tools.scenario import find_scenario, load_scenario
from marine_vehicles.fossen6.description import load_description

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "bags" / "xauv_case2"
CASE2 = find_scenario("xauv_case2").read_text()
MIB = 2**20

#: Nine levels of nine aliases each: 9**9 (387 million) scalars once expanded.
BOMB = "lol0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"lol{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9)}]\n" for i in range(1, 9))
DEEP = "deep: " + "[" * 200 + "]" * 200 + "\n"


def bounded(call: Callable[[], Any], error: type[BaseException], match: str, *, mib: float = 24.0) -> str:
    """Run ``call``, expect ``error`` matching ``match``, with a Python allocation peak under ``mib``; the message."""
    tracemalloc.start()
    try:
        with pytest.raises(error, match=match) as info:
            call()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < mib * MIB, f"peak {peak / MIB:.1f} MiB"
    text = str(info.value)
    assert "\n" not in text      # one line, as the commands print it
    return text


def files_under(folder: Path) -> set[Path]:
    return {p for p in folder.rglob("*")}


@pytest.fixture
def cli(capsys: pytest.CaptureFixture[str]) -> Iterator[Callable[..., tuple[int, str]]]:
    """``marine`` in this process: (exit code, its stderr)."""
    def run(*argv: str) -> tuple[int, str]:
        code = marine_main(list(argv))
        return code, capsys.readouterr().err
    yield run


# --- YAML: scenarios, description files, campaign files, fuzzy rule bases ----------------------------

def test_the_loader_refuses_bombs_recursion_depth_and_size_and_keeps_shared_anchors() -> None:
    bounded(lambda: load_untrusted_yaml(BOMB, "test input"), ParameterError, r"test input: refused: more than")
    bounded(lambda: load_untrusted_yaml("a: &a [1, *a]\n", "x"), ParameterError, r"recursive tree")
    bounded(lambda: load_untrusted_yaml(DEEP, "x"), ParameterError, rf"nested deeper than {MAX_YAML_DEPTH}")
    bounded(lambda: load_untrusted_yaml("[" * 5000 + "]" * 5000, "x"), ParameterError, r"x: (refused|not valid)")
    bounded(lambda: load_untrusted_yaml("a: " + "9" * 5000, "x"), ParameterError, r"x: not valid YAML")
    bounded(lambda: load_untrusted_yaml("a: !!python/object/apply:os.system [true]", "x"), ParameterError,
            r"not valid YAML")
    bounded(lambda: load_untrusted_yaml("a: 1\n" * (MAX_TEXT_BYTES // 5 + 1), "x"), ParameterError,
            r"more than the \d+ a YAML input may have", mib=40)
    # anchors within the bounds (the shipped BlueROV2 thrust curve) load as PyYAML loads them
    shared = "curve: &c [[0, 1], [2, 3]]\nfirst: *c\nsecond: {<<: {k: *c}}\n"
    assert load_untrusted_yaml(shared, "x") == yaml.safe_load(shared)


@pytest.mark.parametrize("hostile, match", [
    (BOMB, "refused: more than"),
    (DEEP, "nested deeper"),
    ("a: &a {b: *a}\n", "recursive tree"),
])
def test_hostile_scenario_files_give_one_parameter_error(tmp_path: Path, hostile: str, match: str) -> None:
    path = tmp_path / "hostile.yaml"
    path.write_text(CASE2 + hostile)
    text = bounded(lambda: load_scenario(path), ParameterError, match)
    assert text.startswith(f"scenario {path}: ")


def test_an_oversized_scenario_file_is_not_read_whole(tmp_path: Path) -> None:
    path = tmp_path / "huge.yaml"
    with path.open("w") as f:
        f.write(CASE2)
        f.write(("# padding" + " " * 1014 + "\n") * (2 * MAX_TEXT_BYTES // 1024))
    bounded(lambda: load_scenario(path), ParameterError, r"larger than the \d+ bytes", mib=2.5 * MAX_TEXT_BYTES / MIB)


def test_hostile_description_campaign_and_rule_files(tmp_path: Path) -> None:
    shipped = ROOT / "marine_vehicles" / "fossen6" / "vehicles" / "bluerov2_heavy.yaml"
    description = tmp_path / "vehicle.yaml"
    description.write_text(shipped.read_text() + BOMB)
    bounded(lambda: load_description(description), ParameterError, r"vehicle description .*refused: more than")
    description.write_text(shipped.read_text() + DEEP)
    bounded(lambda: load_description(description), ParameterError, r"vehicle description .*nested deeper")

    campaign = tmp_path / "campaign.yaml"
    campaign.write_text((ROOT / "campaigns" / "xauv_case2_disturbance.yaml").read_text() + BOMB)
    bounded(lambda: load_campaign(campaign), ParameterError, rf"campaign {campaign}: refused: more than")

    rules = tmp_path / "rules.yaml"
    rules.write_text((ROOT / "controller_nodes" / "fuzzy_pid_rules.yaml").read_text() + BOMB)
    bounded(lambda: load_rule_base(rules), ParameterError, r"fuzzy rule base .*refused: more than")


def test_a_campaign_of_too_many_runs_is_refused_before_listing_them(tmp_path: Path) -> None:
    campaign = tmp_path / "campaign.yaml"
    grid = {f"v{i}": list(range(10)) for i in range(12)}     # 10**12 grid points
    campaign.write_text(yaml.safe_dump({"name": "many", "vehicle": "xauv", "methods": {"fttsmc": "xauv_case2"},
                                        "grid": grid, "apply": {}}))
    bounded(lambda: load_campaign(campaign), ParameterError, r"1000000000000 runs .* more than a campaign may have")


# --- names that would place outputs outside --out ---------------------------------------------------

@pytest.mark.parametrize("name", ["../../escaped", "/tmp/escaped", "..", "a\\b"])
def test_a_scenario_name_that_is_no_plain_file_name_is_refused(tmp_path: Path, cli: Any, name: str) -> None:
    path = tmp_path / "in" / "hostile.yaml"
    path.parent.mkdir()
    path.write_text(CASE2.replace("name: xauv_case2", f"name: {yaml.safe_dump(name).splitlines()[0]}"))
    bounded(lambda: load_scenario(path), ParameterError, r"name .* must be a plain file name")
    before = files_under(tmp_path)
    code, err = cli("run", str(path), "--in-process", "--duration", "0.1", "--out", str(tmp_path / "in" / "out"))
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("marine run: scenario ")
    assert files_under(tmp_path) == before


def test_campaign_and_method_names_are_plain_file_names(tmp_path: Path, cli: Any) -> None:
    campaign = tmp_path / "in" / "campaign.yaml"
    campaign.parent.mkdir()
    for tree, match in [({"name": "../../escaped", "vehicle": "xauv", "methods": {"fttsmc": "xauv_case2"}}, "name"),
                        ({"name": "ok", "vehicle": "xauv", "methods": {"../../escaped": "xauv_case2"}}, "method")]:
        campaign.write_text(yaml.safe_dump(tree))
        bounded(lambda: load_campaign(campaign), ParameterError, rf"campaign .*: {match} .* plain file name")
        before = files_under(tmp_path)
        code, err = cli("campaign", str(campaign), "--out", str(tmp_path / "in" / "out"), "--workers", "1")
        assert code == 2 and err.count("\n") == 1
        assert files_under(tmp_path) == before


# --- bags -----------------------------------------------------------------------------------------

def _golden_copy(tmp_path: Path) -> Path:
    bag = tmp_path / "bag"
    shutil.copytree(GOLDEN, bag)
    return bag


def _rewrite_mcap(source: Path, target: Path, *, schema_data: Callable[[str, bytes], bytes]) -> None:
    """``source``'s messages, channels and ``marine`` record into ``target``, each schema's text through
    ``schema_data(name, data)``."""
    scan = scan_mcap(source)
    with target.open("wb") as f:
        writer = Writer(f, compression=CompressionType.ZSTD)
        writer.start(profile="ros2", library="test")
        for record in scan.metadata:
            writer.add_metadata(record.name, dict(record.metadata))
        schemas = {sid: writer.register_schema(s.name, s.encoding, schema_data(s.name, s.data))
                   for sid, s in scan.schemas.items()}
        channels = {cid: writer.register_channel(c.topic, c.message_encoding, schemas[c.schema_id], dict(c.metadata))
                    for cid, c in scan.channels.items()}
        for m in scan.messages:
            writer.add_message(channels[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence)
        writer.finish()


def _mcap_with_chunk(path: Path, chunk: Chunk) -> Path:
    builder = RecordBuilder()
    Header(profile="ros2", library="test").write(builder)
    chunk.write(builder)
    DataEnd(data_section_crc=0).write(builder)
    Footer(summary_start=0, summary_offset_start=0, summary_crc=0).write(builder)
    path.write_bytes(MAGIC + builder.end() + MAGIC)
    return path


def test_a_truncated_bag_names_the_cut_and_the_repair(tmp_path: Path, cli: Any) -> None:
    bag = _golden_copy(tmp_path)
    mcap = next(bag.glob("*.mcap"))
    mcap.write_bytes(mcap.read_bytes()[: 2 * mcap.stat().st_size // 3])
    bounded(lambda: BagReader(bag), BagError, r"truncated at byte \d+ .*marine bag recover")
    code, err = cli("eval", str(bag), "--out", str(tmp_path / "out"))
    assert code == 2 and err.count("\n") == 1 and "truncated at byte" in err
    assert not (tmp_path / "out").exists()


def test_a_record_claiming_a_huge_length_is_not_allocated(tmp_path: Path) -> None:
    head = MAGIC + struct.pack("<BQ", 0x01, 4 + 4) + struct.pack("<I", 0) + struct.pack("<I", 0)
    path = tmp_path / "huge.mcap"
    path.write_bytes(head + struct.pack("<BQ", 0x06, 2**62) + b"\0" * 64)
    text = bounded(lambda: BagReader(path), BagError, r"truncated at byte 25 ")
    assert f"its record claims {2**62} bytes, 64 are left" in text


def test_a_chunk_claiming_more_than_the_limit_is_refused_before_decompressing(tmp_path: Path) -> None:
    chunk = Chunk(compression="zstd", data=zstandard.compress(b"\0" * 1024), message_start_time=0,
                  message_end_time=0, uncompressed_crc=0, uncompressed_size=2**40)
    path = _mcap_with_chunk(tmp_path / "claim.mcap", chunk)
    bounded(lambda: scan_mcap(path), BagError, rf"chunk claims {2**40} bytes uncompressed, more than the "
            rf"{MAX_CHUNK_BYTES}")


def test_a_zstd_bomb_decompresses_no_further_than_its_chunk_claims(tmp_path: Path) -> None:
    compressor = zstandard.ZstdCompressor().compressobj()      # 256 MiB of zeros in about 8 kB
    bomb = b"".join(compressor.compress(b"\0" * MIB) for _ in range(256)) + compressor.flush()
    chunk = Chunk(compression="zstd", data=bomb, message_start_time=0, message_end_time=0, uncompressed_crc=0,
                  uncompressed_size=MIB)
    path = _mcap_with_chunk(tmp_path / "bomb.mcap", chunk)
    bounded(lambda: scan_mcap(path), BagError, rf"chunk decompresses to more than {MIB} bytes, it claims {MIB}")


def test_a_channel_whose_definition_does_not_match_its_type_is_refused(tmp_path: Path, cli: Any) -> None:
    def float32_covariance(name: str, data: bytes) -> bytes:
        return data.replace(b"float64[36] covariance", b"float32[36] covariance") if name == "nav_msgs/msg/Odometry" \
            else data

    path = tmp_path / "wrong_schema.mcap"
    _rewrite_mcap(next(GOLDEN.glob("*.mcap")), path, schema_data=float32_covariance)
    bounded(lambda: record_from_bag(path), BagError,
            r"topic '/odom': the bag's definition of nav_msgs/msg/Odometry does not match the installed one "
            r"\(field 'pose' has another type or layout\)")
    with BagReader(path) as reader:
        with pytest.raises(BagError, match="does not match the installed one"):
            next(reader.deserialized(["/odom"]))
        assert len(reader.columns("/odom")["log_time_ns"]) > 0      # the bag's own definition still reads it
    code, err = cli("eval", str(path), "--out", str(tmp_path / "out"))
    assert code == 2 and err.count("\n") == 1 and "does not match the installed one" in err
    # the golden bag's own definitions match
    assert record_from_bag(GOLDEN).topics


def test_a_hostile_metadata_yaml_is_one_bag_error(tmp_path: Path) -> None:
    bag = _golden_copy(tmp_path)
    meta = bag / "metadata.yaml"
    original = meta.read_text()
    meta.write_text(original + BOMB)
    bounded(lambda: BagReader(bag), BagError, r"metadata.yaml: refused: more than")
    meta.write_text(original.replace("xauv_case2_0.mcap", "../../outside.mcap"))
    (tmp_path / "outside.mcap").write_bytes(next(bag.glob("*.mcap")).read_bytes())
    before = files_under(tmp_path)
    bounded(lambda: BagReader(bag), BagError, r"relative_file_paths entry '../../outside.mcap' must be a plain")
    bounded(lambda: recover_bag(bag, force=True), BagError, r"must be a plain file name")
    with pytest.raises(BagError):
        check_bag(bag)
    assert files_under(tmp_path) == before


def test_a_bag_naming_its_scenario_with_a_path_writes_nothing_outside_out(tmp_path: Path, cli: Any) -> None:
    bag = _golden_copy(tmp_path)
    meta = bag / "metadata.yaml"
    tree = yaml.safe_load(meta.read_text())
    escaped = tmp_path / "escaped"
    tree["rosbag2_bagfile_information"]["custom_data"]["marine.scenario_name"] = str(escaped)
    meta.write_text(yaml.safe_dump(tree, sort_keys=False))
    before = files_under(tmp_path)
    code, err = cli("eval", str(bag), "--out", str(tmp_path / "out"))
    assert code == 2 and err.count("\n") == 1 and "must be a plain file name" in err
    assert files_under(tmp_path) == before and not escaped.with_suffix(".yaml").exists()
    with pytest.raises(MarineError, match="stored scenario: scenario name .* must be a plain file name"):
        record_from_bag(bag)

"""The launcher's refusals (``marine run``, ``scripts/run_scenario.sh``): unknown scenario, malformed scenario
files, an existing bag directory; its children's scheduling and DDS profile."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from marine_msgs_py.errors import ParameterError
from marine_tools.cli import main as marine
from marine_tools.launcher import _lockstep_child, run_scenario
from marine_tools.scenario import load_scenario


def test_unknown_scenario_is_named_with_the_known_ones(capsys):
    assert marine(["run", "no_such_case"]) == 2
    err = capsys.readouterr().err
    assert "unknown scenario 'no_such_case'" in err and "xauv_case2" in err


def test_scenario_without_executables_or_sections_is_refused(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("plant:\n  ros__parameters: {duration: 1.0}\n")
    with pytest.raises(ParameterError, match="missing section 'scenario'"):
        load_scenario(bad)
    bad.write_text("scenario:\n  ros__parameters: {name: x, vehicle: xauv, executables: [xauv_plant]}\n")
    with pytest.raises(ParameterError, match="'package/executable'"):
        load_scenario(bad)
    bad.write_text("scenario:\n  ros__parameters: {name: x, vehicle: xauv, executables: [marine_bags/recorder]}\n")
    with pytest.raises(ParameterError, match="starts no plant"):
        load_scenario(bad)


def test_existing_bag_directory_is_refused(tmp_path):
    with pytest.raises(ParameterError, match="exists already"):
        run_scenario("xauv_open_loop", bag_dir=tmp_path, progress=False)


def test_lockstep_children_run_under_sched_batch():
    probe = "import os; print(os.sched_getscheduler(0))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True,
                         preexec_fn=_lockstep_child).stdout
    assert int(out) == os.SCHED_BATCH


def test_nodes_get_our_fast_dds_profile_unless_one_is_set(monkeypatch):
    import xml.etree.ElementTree as ET

    from marine_tools.launcher import ros_environment
    monkeypatch.delenv("FASTRTPS_DEFAULT_PROFILES_FILE", raising=False)
    profile = ros_environment(7)["FASTRTPS_DEFAULT_PROFILES_FILE"]
    ns = {"f": "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"}
    writer = ET.parse(profile).getroot().find("f:data_writer", ns)
    assert writer.get("is_default_profile") == "true"
    assert writer.find("f:times/f:heartbeatPeriod/f:nanosec", ns).text == "100000000"
    monkeypatch.setenv("FASTRTPS_DEFAULT_PROFILES_FILE", "/etc/mine.xml")
    assert ros_environment(7)["FASTRTPS_DEFAULT_PROFILES_FILE"] == "/etc/mine.xml"

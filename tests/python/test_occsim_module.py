"""The occsim Python module against the occsim program: the same channels bit for bit, the same
summary, the same errors; numpy views without copies; sweeps on threads equal to single runs."""
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import occsim

SOURCE = os.environ["OCCSIM_SOURCE_DIR"]
BINARY = os.environ["OCCSIM_BINARY"]
SCENE = os.path.join(SOURCE, "scenes", "frontal_belted.toml")
SHORT = {"sim.duration_s": 0.03}


def read_channels_csv(path):
    with open(path) as f:
        names = f.readline().strip().split(",")
        # float() reads shortest round-trip digits back to the same double.
        rows = [[float(x) for x in line.split(",")] for line in f]
    return names, np.array(rows)


def program_channels_csv(out, precision):
    subprocess.run([BINARY, "run", SCENE, "--out", str(out), "--no-render", "--no-plot",
                    "--set", "sim.duration_s=0.03",
                    "--set", "output.channels_csv_precision=" + precision],
                   check=True, capture_output=True)
    return read_channels_csv(out / "channels.csv")


def test_channels_equal_the_programs_channels_csv_bit_for_bit(tmp_path):
    run = occsim.run(SCENE, set=SHORT)
    out = tmp_path / "cli"
    names, values = program_channels_csv(out, "float64")
    assert list(run.channels.keys()) == names
    for i, name in enumerate(names):
        assert np.array_equal(run.channels[name], values[:, i]), name
    # At the default float32, time_s exact and every other channel the same 32-bit floats.
    names32, values32 = program_channels_csv(tmp_path / "cli32", "float32")
    assert names32 == names
    assert np.array_equal(run.channels["time_s"], values32[:, 0])
    for i, name in enumerate(names[1:], start=1):
        assert np.array_equal(run.channels[name].astype(np.float32),
                              values32[:, i].astype(np.float32)), name
    import json
    summary = json.load(open(out / "summary.json"))
    for key, value in run.summary.items():
        assert summary[key] == value, key
    assert run.complete and run.scene == "frontal_belted"


def test_a_run_written_to_a_folder_gives_what_the_run_in_memory_gives(tmp_path):
    # channels.csv at float64, read back exactly; at the default float32 the same 32-bit floats.
    written = occsim.run(SCENE, set={**SHORT, "output.channels_csv_precision": "float64"},
                         out=str(tmp_path / "run"))
    alone = occsim.run(SCENE, set=SHORT)
    assert (tmp_path / "run" / "channels.csv").exists()
    assert written.summary == alone.summary
    assert np.array_equal(written.channels["neck_fz_N"], alone.channels["neck_fz_N"])
    written32 = occsim.run(SCENE, set=SHORT, out=str(tmp_path / "run32"))
    assert written32.summary == alone.summary
    assert np.array_equal(written32.channels["neck_fz_N"].astype(np.float32),
                          alone.channels["neck_fz_N"].astype(np.float32))


def test_a_run_written_as_channels_npz_reads_back_as_numpy_and_the_module_read_it(tmp_path):
    # output.channels_format = "npz": the module reads the archive back, and numpy.load gives
    # the same columns under the same names.
    written = occsim.run(SCENE, set={**SHORT, "output.channels_format": "npz"},
                         out=str(tmp_path / "run"))
    alone = occsim.run(SCENE, set=SHORT)
    assert not (tmp_path / "run" / "channels.csv").exists()
    with np.load(tmp_path / "run" / "channels.npz") as z:
        assert z.files == list(alone.channels.keys())
        for name in z.files:
            assert np.array_equal(z[name], alone.channels[name]), name
    assert np.array_equal(written.channels["neck_fz_N"], alone.channels["neck_fz_N"])


def test_channels_are_read_only_views_of_one_buffer_that_keep_the_run_alive():
    run = occsim.run(SCENE, set=SHORT)
    head, chest = run.channels["head_ax_g"], run.channels["chest_ax_g"]
    # Columns of the run's one row-major buffer: strided by a row, both owned by the Run.
    assert head.strides == (8 * len(run.channels),)
    assert head.base is chest.base and head.base is not None
    assert not head.flags.writeable
    with pytest.raises(ValueError):
        head[0] = 1.0
    first = head[5]
    del run
    assert head[5] == first
    assert occsim.run(SCENE, set=SHORT).units["head_ax_mps2"] == "m/s^2"


def test_bad_input_raises_input_error_with_the_programs_text():
    with pytest.raises(occsim.InputError) as error:
        occsim.run(SCENE, set={"pulse.speed_kmh": 900})
    assert isinstance(error.value, ValueError)
    assert str(error.value) == (
        "command line: --set pulse.speed_kmh: 900 is outside the allowed range (allowed: 0 to "
        "200 km/h)\ncommand line: --set pulse.speed_kmh: a half_sine pulse needs a velocity "
        "change (allowed: above 0 to 200 km/h)")
    with pytest.raises(occsim.InputError, match="does not exist"):
        occsim.run(os.path.join(SOURCE, "scenes", "no_such_scene.toml"))


def test_a_sweep_on_two_threads_gives_each_case_as_a_single_run_does():
    speeds = [30, 50]
    runs = occsim.sweep(SCENE, {"pulse.speed_kmh": speeds}, jobs=2, set=SHORT)
    assert len(runs) == 2
    for speed, run in zip(speeds, runs):
        alone = occsim.run(SCENE, set={**SHORT, "pulse.speed_kmh": speed})
        assert np.array_equal(run.channels["head_ax_g"], alone.channels["head_ax_g"])
        assert run.summary == alone.summary


def test_body_reports_the_subject_as_occsim_body_does():
    body = occsim.body(subject="p95", posture="guide_3")
    mass = sum(s["mass_kg"] for s in body["segments"])
    assert mass == pytest.approx(body["whole_body"]["mass_kg"], rel=1e-12)


def test_body_from_stature_and_mass_weighs_the_mass_asked_for():
    body = occsim.body(stature_m=1.8, mass_kg=85)
    assert body["subject"] == "stature 1.8 m, mass 85 kg"
    assert body["whole_body"]["mass_kg"] == pytest.approx(85, rel=1e-12)
    with pytest.raises(occsim.InputError, match="body-mass index of 6.17"):
        occsim.body(stature_m=1.8, mass_kg=20)


def test_body_builds_hustons_17_segments_for_a_woman():
    body = occsim.body(model="huston17", subject="f50")
    assert len(body["segments"]) == 17
    assert len(body["joints"]) == 16
    # Huston's Table A.2.5: 131.92 lb.
    assert body["whole_body"]["mass_kg"] == pytest.approx(131.92 * 0.45359237, rel=1e-3)
    tall = occsim.body(model="huston17", stature_m=1.7, mass_kg=60, sex="female")
    assert tall["whole_body"]["mass_kg"] == pytest.approx(60, rel=1e-12)


def test_to_isomme_writes_a_data_set(tmp_path):
    occsim.run(SCENE, set=SHORT).to_isomme(str(tmp_path / "TEST1"))
    assert (tmp_path / "TEST1" / "frontal_belted.mme").exists()
    assert (tmp_path / "TEST1" / "Channel" / "frontal_belted.chn").exists()


def test_ctrl_c_stops_a_run_with_keyboard_interrupt():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        occsim.run(SCENE, set={"sim.duration_s": 10})
    timer.join()

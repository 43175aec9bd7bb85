"""pytest tests of `import dancenet` (src/python/module.cpp), run by ctest (label python) with
PYTHONPATH at the build's module and DANCENET_BINARY at the command line it must agree with:
results equal the command line's, bad input raises with its message, two threads at once."""
import json
import os
import subprocess
import threading
import wave

import numpy as np
import pytest

import dancenet

BINARY = os.environ["DANCENET_BINARY"]
SOURCE = os.environ["DANCENET_SOURCE_DIR"]


@pytest.fixture(scope="session")
def song(tmp_path_factory):
    """The first 6 s of data/demo.wav (22050 Hz mono), as a file of its own."""
    path = str(tmp_path_factory.mktemp("song") / "song.wav")
    with wave.open(os.path.join(SOURCE, "data", "demo.wav")) as src, wave.open(path, "wb") as dst:
        dst.setparams(src.getparams())
        dst.writeframes(src.readframes(6 * src.getframerate()))
    return path


def cli(*args, check=True):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=check)


def flat_bar_model(path, beats_per_bar):
    """A bar model file of one meter with every weight 0: its bars are exactly that many beats."""
    path.write_text(json.dumps({
        "format": "dancenet-bar-model", "version": 1,
        "cues": ["harmony_change", "half_bar_change", "bass_onset", "bass_loudness_rise", "onset", "high_onset", "level"],
        "meters": [{"beats_per_bar": beats_per_bar, "bias": 0, "position_weights": [[0.0] * 7] * beats_per_bar,
                    "repeat_weights": [0.0] * 7}]}))
    return str(path)


def test_version_is_the_librarys():
    assert dancenet.__version__.count(".") == 2
    assert "generate" in dancenet.generate.__doc__ and "seed" in dancenet.generate.__doc__


def test_a_dance_exports_to_the_command_lines_bytes(song, tmp_path):
    dance = dancenet.generate(song, seed=5)
    for ext in (".json", ".glb"):
        ours, theirs = tmp_path / ("py" + ext), tmp_path / ("cli" + ext)
        dancenet.export(dance, str(ours))
        cli("generate", song, "--seed", "5", "--out", str(theirs))
        assert ours.read_bytes() == theirs.read_bytes(), ext


def test_the_arrays_describe_the_dance(song):
    d = dancenet.generate(song, seed=1)
    assert d.fps == 30 and len(d.joint_names) == 24 and d.parents[0] == -1
    assert d.root_positions.shape == (d.frames, 3)
    assert d.rotations.shape == (d.frames, 24, 4)
    assert d.key_poses.shape == (len(d.beats), 24, 7)
    np.testing.assert_allclose(np.linalg.norm(d.rotations, axis=2), 1.0, atol=1e-4)
    assert not np.array_equal(d.rotations, dancenet.generate(song, seed=2).rotations)
    # The tracker's confidence, as `dancenet beats --json` reports it for the same song.
    assert d.beat_confidence == pytest.approx(json.loads(cli("beats", song, "--json").stdout)["confidence"], rel=1e-9)
    assert 0.5 < d.beat_confidence <= 1


def test_samples_give_the_files_dance_and_beats(song):
    samples, rate = dancenet.load_audio(song)
    assert rate == 22050 and samples.dtype == np.float32 and samples.ndim == 1
    from_file = dancenet.generate(song, seed=3)
    stereo = np.stack([samples, samples], axis=1)
    from_samples = dancenet.generate(stereo, rate=rate, seed=3)
    np.testing.assert_array_equal(from_samples.rotations, from_file.rotations)
    np.testing.assert_array_equal(from_samples.beats, from_file.beats)
    beats = dancenet.beats(samples, rate)
    listed = np.array([float(t) for t in cli("beats", song).stdout.split()])
    np.testing.assert_allclose(beats, listed, atol=5e-4)  # the command line prints milliseconds
    features = dancenet.features(samples, rate)
    assert features.shape == (1 + len(samples) // 512, 52)


def test_bad_input_raises_with_the_command_lines_message(song, tmp_path):
    missing = str(tmp_path / "missing.wav")
    with pytest.raises(OSError, match="missing.wav: no such file"):
        dancenet.generate(missing)
    with pytest.raises(OSError, match="missing.wav: no such file"):
        dancenet.load_audio(missing)
    samples = np.full(22050, 0.1, dtype=np.float32)
    samples[100] = np.nan
    with pytest.raises(ValueError, match="PCM buffer: contains non-finite"):
        dancenet.beats(samples, 22050)
    with pytest.raises(ValueError, match="unsupported sample rate 0 Hz"):
        dancenet.beats(np.ones(100, dtype=np.float32), 0)
    with pytest.raises(ValueError, match="no audio samples"):
        dancenet.features(np.zeros(0, dtype=np.float32), 22050)
    with pytest.raises(ValueError, match="no beat found"):
        dancenet.generate(np.zeros(22050 * 3, dtype=np.float32), rate=22050)
    with pytest.raises(ValueError, match="rate"):
        dancenet.generate(samples)
    corrupt = tmp_path / "corrupt.safetensors"
    corrupt.write_bytes(b"x" * 1000)
    with pytest.raises(OSError, match="corrupt.safetensors"):
        dancenet.generate(song, model=str(corrupt))
    with pytest.raises(ValueError, match="sampling"):
        dancenet.export(dancenet.generate(song), str(tmp_path / "x.glb"), sampling="cubic")


def test_two_threads_generate_at_once(song):
    model = dancenet.Model()
    want = {seed: dancenet.generate(song, seed=seed, model=model).rotations for seed in (11, 12)}
    got = {}

    def run(seed):
        got[seed] = dancenet.generate(song, seed=seed, model=model).rotations

    threads = [threading.Thread(target=run, args=(seed,)) for seed in (11, 12)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for seed in (11, 12):
        np.testing.assert_array_equal(got[seed], want[seed])


def test_tempo_and_beats_give_the_command_lines_dance(song, tmp_path):
    given = np.arange(0.5, 5.5, 0.55)
    beats_file = tmp_path / "mine.txt"
    beats_file.write_text("".join(f"{t!r}\n" for t in given))
    for kwargs, option in (({"tempo": 240}, ["--tempo", "240"]), ({"beats": given}, ["--beats", str(beats_file)])):
        ours, theirs = tmp_path / "py.json", tmp_path / "cli.json"
        dance = dancenet.generate(song, seed=3, **kwargs)
        dancenet.export(dance, str(ours))
        cli("generate", song, "--seed", "3", *option, "--out", str(theirs))
        assert ours.read_bytes() == theirs.read_bytes(), option
        assert dance.beat_confidence == 1.0
    np.testing.assert_array_equal(dancenet.generate(song, beats=list(given)).beats, given)


def test_bad_tempi_and_beats_raise_the_command_lines_message(song, tmp_path):
    for tempo in (float("nan"), 500, 5, float("inf")):
        message = subprocess.run([BINARY, "generate", song, "--tempo", str(tempo), "--out", str(tmp_path / "x.json")],
                                 capture_output=True, text=True).stderr.strip().removeprefix("dancenet: ")
        assert message.startswith("tempo ") and "is not in 30..400" in message
        with pytest.raises(ValueError) as raised:
            dancenet.generate(song, tempo=tempo)
        assert str(raised.value) == message
    for beats, problem in (([1.0, 2.0, 1.5], "beat 3 (1.500000 s) is not after the beat before it"),
                           ([1.0], "1 beat(s); at least 2 are needed"),
                           ([], "0 beat(s); at least 2 are needed"),
                           ([0.5, float("nan")], "is not a time"),
                           ([1.0, 2.0, 30.0], "is after the end of the song")):
        with pytest.raises(ValueError, match=r"^options\.beats: .*" + problem.replace("(", r"\(").replace(")", r"\)")):
            dancenet.generate(song, beats=np.array(beats))
    with pytest.raises(ValueError, match="excludes"):
        dancenet.generate(song, tempo=120, beats=[1.0, 2.0])
    with pytest.raises(ValueError, match="1-D"):
        dancenet.generate(song, beats=np.ones((2, 2)))
    assert not (tmp_path / "x.json").exists()


def test_rhythm_is_what_dancenet_beats_json_prints(song, tmp_path):
    want = json.loads(cli("beats", song, "--json").stdout)
    got = dancenet.rhythm(song)
    for key in ("tempo_bpm", "confidence", "beats_per_bar", "bar_confidence"):
        assert got[key] == want[key], key
    for key in ("beats", "downbeats", "beat_in_bar", "phrase_starts"):
        np.testing.assert_array_equal(got[key], want[key], err_msg=key)
    assert got["beat_in_phrase"].shape == got["beats"].shape
    samples, rate = dancenet.load_audio(song)
    np.testing.assert_array_equal(dancenet.rhythm(samples, rate)["beats"], got["beats"])
    # The caller's beats (every other one) and bar model, as `dancenet beats --beats --bar-model`.
    beats_file, model = tmp_path / "half.json", flat_bar_model(tmp_path / "bars.json", 3)
    beats_file.write_text(json.dumps({"beats": got["beats"][::2].tolist()}))
    ours = dancenet.rhythm(song, beats=got["beats"][::2], bar_model=model)
    theirs = json.loads(cli("beats", song, "--json", "--beats", str(beats_file), "--bar-model", model).stdout)
    assert ours["beats_per_bar"] == theirs["beats_per_bar"] == 3
    np.testing.assert_array_equal(ours["downbeats"], theirs["downbeats"])
    assert dancenet.rhythm(song, tempo=90)["tempo_bpm"] == 90
    assert len(dancenet.rhythm(np.zeros(22050 * 3, dtype=np.float32), 22050)["beats"]) == 0  # no pulse, no beats


def test_a_player_page_marks_the_bars_of_the_callers_model(song, tmp_path):
    model = flat_bar_model(tmp_path / "five.json", 5)
    ours, theirs = tmp_path / "py.html", tmp_path / "cli.html"
    dancenet.export_player(dancenet.generate(song, seed=5), str(ours), bar_model=model)
    cli("generate", song, "--seed", "5", "--out", str(theirs), "--bar-model", model)
    assert ours.read_bytes() == theirs.read_bytes()
    assert b'"beats_per_bar":5' in ours.read_bytes()
    with pytest.raises(OSError, match="cannot open bar model"):
        dancenet.export_player(dancenet.generate(song), str(tmp_path / "x.html"), bar_model=str(tmp_path / "none.json"))
    with pytest.raises(ValueError, match="ends in .html"):
        dancenet.export_player(dancenet.generate(song), str(tmp_path / "x.glb"))
    samples, rate = dancenet.load_audio(song)
    with pytest.raises(ValueError, match="needs the song"):
        dancenet.export_player(dancenet.generate(samples, rate=rate), str(tmp_path / "x.html"))
    assert not (tmp_path / "x.html").exists() and not (tmp_path / "x.glb").exists()


def test_generate_finds_the_dances_bars_by_its_bar_model(song, tmp_path):
    """generate(bar_model=...) is `dancenet generate --bar-model`: the dance's bars are the model's
    (5 beats each), its .json and page the command line's bytes; a missing model is OSError."""
    model = flat_bar_model(tmp_path / "five.json", 5)
    dance = dancenet.generate(song, seed=5, bar_model=model)
    beats, downbeats = list(dance.beats), list(dance.downbeats)
    assert len(downbeats) >= 2
    first = beats.index(downbeats[0])
    assert downbeats == beats[first::5]
    assert list(dance.phrase_starts) == downbeats[downbeats.index(dance.phrase_starts[0])::2]
    shipped = dancenet.generate(song, seed=5)
    assert list(shipped.downbeats) != downbeats
    np.testing.assert_array_equal(shipped.rotations, dance.rotations)
    for ext in (".json", ".html"):
        ours, theirs = tmp_path / f"py{ext}", tmp_path / f"cli{ext}"
        dancenet.export(dance, str(ours))
        cli("generate", song, "--seed", "5", "--out", str(theirs), "--bar-model", model)
        assert ours.read_bytes() == theirs.read_bytes(), ext
    assert json.loads((tmp_path / "py.json").read_text())["bars"] == downbeats
    with pytest.raises(OSError, match="none.json"):
        dancenet.generate(song, bar_model=str(tmp_path / "none.json"))


def test_rhythm_bad_input_raises_with_the_librarys_message(song, tmp_path):
    missing = str(tmp_path / "none.json")
    with pytest.raises(OSError, match="cannot open bar model") as e:
        dancenet.rhythm(song, bar_model=missing)
    assert str(e.value) == cli("beats", song, "--json", "--bar-model", missing, check=False).stderr.strip()[len("dancenet: "):]
    with pytest.raises(ValueError, match="0 beat"):
        dancenet.rhythm(song, beats=[])  # the caller's empty list, not "track them"
    with pytest.raises(ValueError, match="excludes"):
        dancenet.rhythm(song, tempo=100, beats=[1.0, 2.0])
    with pytest.raises(ValueError, match="is not in 30..400"):
        dancenet.rhythm(song, tempo=1000)
    with pytest.raises(ValueError, match="after the end of the song"):
        dancenet.rhythm(song, beats=[1.0, 2.0, 60.0])
    with pytest.raises(ValueError, match="rate"):
        dancenet.rhythm(song, 44100)


def test_fit_reports_what_dancenet_fit_reports(song, tmp_path):
    motion = tmp_path / "dance.bvh"
    dancenet.export(dancenet.generate(song, seed=2), str(motion))
    beats_file = tmp_path / "keys.txt"
    keys = np.arange(0.0, 5.0, 0.45)
    beats_file.write_text("".join(f"{t!r}\n" for t in keys))

    def same(ours, *option):
        theirs = json.loads(cli("fit", str(motion), *option, "--json").stdout)
        for name in theirs["methods"]:  # the fitting times differ, nothing else
            del theirs["methods"][name]["seconds"], ours["methods"][name]["seconds"]
        assert ours == theirs, option

    same(dancenet.fit(str(motion), interval=0.5), "--interval", "0.5")
    same(dancenet.fit(str(motion), beats=keys, start_frame=3), "--beats", str(beats_file), "--start-frame", "3")
    same(dancenet.fit(str(motion), music=song), "--music", song)
    report = dancenet.fit(str(motion), interval=0.5)
    assert report["joints"] == 24 and set(report["methods"]) >= {"paper", "lsq"}
    assert "interval" in dancenet.fit.__doc__ and "ValueError" in dancenet.evaluate.__doc__


def test_fit_bad_input_raises_with_the_command_lines_message(song, tmp_path):
    with pytest.raises(OSError, match="missing.bvh"):
        dancenet.fit(str(tmp_path / "missing.bvh"), interval=0.5)
    motion = tmp_path / "dance.json"
    dancenet.export(dancenet.generate(song), str(motion))
    with pytest.raises(ValueError, match="dance.json: --start-frame 100000 is past its"):
        dancenet.fit(str(motion), interval=0.5, start_frame=100000)
    with pytest.raises(ValueError, match="fewer than 2 key times fall inside the motion"):
        dancenet.fit(str(motion), beats=[100.0, 200.0])
    with pytest.raises(ValueError, match="finite and increasing"):
        dancenet.fit(str(motion), beats=[1.0, 0.5])
    with pytest.raises(ValueError, match="one of music, beats or interval"):
        dancenet.fit(str(motion))
    with pytest.raises(ValueError, match="positive"):
        dancenet.fit(str(motion), interval=-1)
    with pytest.raises(OSError, match="nothing.wav"):
        dancenet.fit(str(motion), music=str(tmp_path / "nothing.wav"))


def test_evaluate_scores_as_dancenet_eval_does(song, tmp_path):
    generated = [dancenet.generate(song, seed=s) for s in (1, 2)]
    # Other beats (twice the tempo): each pair is scored on its ground truth's, as eval pairs files.
    truth = [dancenet.generate(song, seed=s, variation=0.5, tempo=240) for s in (3, 4)]
    (tmp_path / "gen").mkdir()
    (tmp_path / "ref").mkdir()
    for i, (g, r) in enumerate(zip(generated, truth)):
        dancenet.export(g, str(tmp_path / "gen" / f"song{i}.json"))
        dancenet.export(r, str(tmp_path / "ref" / f"song{i}.json"))
    theirs = json.loads(cli("eval", "--motions", str(tmp_path / "gen"), "--reference", str(tmp_path / "ref"), "--json").stdout)
    ours = dancenet.evaluate(generated, truth)
    assert ours["songs"] == 2
    for row in ("metrics", "ground_truth"):
        assert set(ours[row]) == set(theirs[row])
        for name, value in theirs[row].items():
            # The command reads the dances back from their JSON files and recomputes their
            # poses in float; FID's matrix square root of two songs' rank-deficient covariances
            # amplifies that rounding (1.1e-5 relative on FID_k, measured on these dances).
            assert ours[row][name] == pytest.approx(value, rel=1e-4, abs=1e-9), (row, name)
    # The same dances as numpy arrays score the same.
    arrays = [[{"positions": d.joint_positions, "parameters": d.pose_vectors, "beats": d.beats} for d in set_]
              for set_ in (generated, truth)]
    assert arrays[0][0]["positions"].shape == (generated[0].frames, 24, 3)
    assert dancenet.evaluate(*arrays) == ours


def test_evaluate_bad_input_raises_naming_the_dance(song):
    d = dancenet.generate(song)
    ok = {"positions": d.joint_positions, "beats": d.beats}
    with pytest.raises(ValueError, match="they pair by index"):
        dancenet.evaluate([d, d], [d])
    with pytest.raises(ValueError, match=r"generated\[1\]: 'positions' must be frames x joints x 3"):
        dancenet.evaluate([ok, {"positions": np.zeros((10, 24))}], [ok, ok])
    nan = {"positions": np.where(np.arange(24 * 3).reshape(1, 24, 3) == 5, np.nan, d.joint_positions), "beats": d.beats}
    with pytest.raises(ValueError, match=r"generated\[0\]"):
        dancenet.evaluate([nan, ok], [ok, ok])
    with pytest.raises(ValueError, match="no music beats"):
        dancenet.evaluate([{"positions": d.joint_positions}] * 2, [{"positions": d.joint_positions}] * 2)
    with pytest.raises(ValueError, match="fact"):
        dancenet.evaluate([d, d], [d, d], beat_align="nope")

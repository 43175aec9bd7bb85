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


def cli(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, check=True)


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

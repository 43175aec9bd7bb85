#!/usr/bin/python3
"""Songs with exactly known bars in many styles, for fitting the bar model (tools/fit-bars).

MMA (Musical MIDI Accompaniment, Debian's mma) ships a library of grooves that people wrote
for rock, pop ballads, swing, latin, waltzes, marches, country, jazz and more. For the main
groove of every style file of its standard library in 3/4 or 4/4 this writes a 16-bar song
at a tempo drawn from 70-170 BPM, with one of three harmonic rhythms (so that a chord change
is not always a downbeat): a chord per bar, a chord per two bars, or two chords in every
other bar (the second on beat 3, as in "C / G /"); then it has mma
turn it into MIDI (with its time signature), renders that with fluidsynth and the TimGM6mb
soundfont at 22050 Hz, and takes the beats and downbeats from the MIDI file's own tempo and
time-signature maps, as tools/midi_songs.py does.

Usage: /usr/bin/python3 tools/mma_songs.py OUTDIR
Writes OUTDIR/STYLE.wav and OUTDIR/STYLE.json ({"beats", "downbeats", "bpm", "meter",
"groove", "harmonic_rhythm"}) per style, and skips styles already rendered. Needs the Debian packages mma,
fluidsynth, timgm6mb-soundfont and python3-mido.
"""
import glob
import json
import os
import random
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import midi_songs  # noqa: E402

LIBRARY = "/usr/share/mma/lib/stdlib"
PROGRESSION = ["C", "Am", "Dm7", "G7", "C", "F", "G7", "C", "Em", "Am", "F", "G", "C", "Dm", "G7", "C"]


def bars(rhythm, beats_per_bar):
    """The 16 bars' chords in mma's notation for a harmonic rhythm: "bar", "two bars" or "split"."""
    if rhythm == "two bars":
        return [PROGRESSION[i // 2] for i in range(16)]
    if rhythm == "split":  # every other bar: this chord, then the next one's from beat 3
        rest = " /" * (beats_per_bar - 3)
        return [f"{c} / {PROGRESSION[(i + 1) % 16]}{rest}" if i % 2 else c for i, c in enumerate(PROGRESSION)]
    return PROGRESSION


def main(out):
    os.makedirs(out, exist_ok=True)
    styles = sorted(glob.glob(f"{LIBRARY}/*.mma"))
    if not styles:
        raise SystemExit(f"{LIBRARY}: no groove library (install mma)")
    rng = random.Random(5)  # the same tempi on every run
    for path in styles:
        text = open(path, errors="replace").read()
        groove = re.search(r"^DefGroove\s+(\S+)", text, re.M)
        metre = re.search(r"^\s*Time\s+(\d+)", text, re.M)
        if not groove or not metre or metre.group(1) not in ("3", "4"):
            continue
        bpm, rhythm = rng.randint(70, 170), rng.choice(["bar", "bar", "two bars", "split", "split"])
        name = os.path.splitext(os.path.basename(path))[0]
        wav, meta, mid, song = (f"{out}/{name}.{ext}" for ext in ("wav", "json", "mid", "mma"))
        if os.path.exists(wav) and os.path.exists(meta):
            continue
        with open(song, "w") as f:
            f.write(f"RndSeed 1\nTempo {bpm}\nGroove {groove.group(1)}\n")  # RndSeed: the same humanising each run
            f.writelines(f"{bar} {chords}\n" for bar, chords in enumerate(bars(rhythm, int(metre.group(1))), 1))
        subprocess.run(["mma", song, "-f", mid], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        beats, downbeats, _, time_signature = midi_songs.beat_times(mid)
        subprocess.run(["fluidsynth", "-ni", "-q", "-r", "22050", "-g", "0.6", "-F", wav + ".tmp", midi_songs.SOUNDFONT,
                        mid], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.replace(wav + ".tmp", wav)
        with open(meta, "w") as f:
            json.dump({"beats": [round(b, 5) for b in beats], "downbeats": downbeats, "bpm": bpm,
                       "meter": time_signature, "groove": groove.group(1), "harmonic_rhythm": rhythm}, f)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

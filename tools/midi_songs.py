#!/usr/bin/python3
"""Real compositions with exactly known beats, for the beat tracker's tests.

Renders every MIDI file of Debian's openttd-openmsx package (31 pieces by several
composers: ragtime, blues, swing, jazz, pop and marches, 60-200 BPM, 4/4, 3/4, 5/4, 6/4)
to a 22050 Hz WAV with fluidsynth and the TimGM6mb General MIDI soundfont, and writes
each piece's beat times from its own tempo map: one beat per quarter note (MIDI's
ticks_per_beat), from the first quarter at or before the first note to the last note, and
its downbeats (bar starts) from its time-signature map, counted from tick 0.

Usage: /usr/bin/python3 tools/midi_songs.py OUTDIR
Writes OUTDIR/NAME.wav and OUTDIR/NAME.json ({"beats", "downbeats", "bpm", "meter"}) per piece, and
skips pieces already rendered. Needs the Debian packages openttd-openmsx, fluidsynth,
timgm6mb-soundfont and python3-mido (tools/setup installs them).
"""
import glob
import json
import os
import subprocess
import sys

import mido

MIDI_DIR = "/usr/share/games/openttd/baseset/openmsx"
SOUNDFONT = "/usr/share/sounds/sf2/TimGM6mb.sf2"


def beat_times(path):
    """Quarter-note times in seconds from the file's merged tempo map, and its first tempo and metre."""
    mid = mido.MidiFile(path)
    tpb = mid.ticks_per_beat
    tempos, metres, first, last = [], [], None, 0
    for track in mid.tracks:
        tick = 0
        for msg in track:
            tick += msg.time
            if msg.type == "set_tempo":
                tempos.append((tick, msg.tempo))
            elif msg.type == "time_signature":
                metres.append((tick, f"{msg.numerator}/{msg.denominator}"))
            elif msg.type == "note_on" and msg.velocity > 0:
                first = tick if first is None else min(first, tick)
                last = max(last, tick)
    if first is None:
        raise SystemExit(f"{path}: no notes")
    tempos.sort()

    def seconds(tick):  # MIDI's default tempo is 500000 µs per quarter until the first set_tempo
        tempo, at, s = 500000, 0, 0.0
        for t, value in tempos:
            if t >= tick:
                break
            s += (t - at) * tempo / tpb / 1e6
            at, tempo = t, value
        return s + (tick - at) * tempo / tpb / 1e6

    beats = [seconds(k * tpb) for k in range(first // tpb, last // tpb + 1)]
    bpm = 60e6 / (tempos[0][1] if tempos else 500000)
    return beats, bar_starts(metres, tpb, first, last, seconds), bpm, (min(metres)[1] if metres else "4/4")


def bar_starts(metres, tpb, first, last, seconds):
    """Downbeat times: bars of each time signature (4/4 until the first one) from its tick on,
    those within the beats' span (from the quarter at or before the first note)."""
    changes = sorted((tick, sig) for tick, sig in metres) or [(0, "4/4")]
    if changes[0][0] > 0:
        changes.insert(0, (0, "4/4"))
    ticks = []
    for i, (tick, sig) in enumerate(changes):
        num, den = (int(x) for x in sig.split("/"))
        bar = num * tpb * 4 // den
        end = changes[i + 1][0] if i + 1 < len(changes) else last + 1
        ticks += range(tick, end, bar)
    lo = first // tpb * tpb
    return [round(seconds(t), 5) for t in ticks if lo <= t <= last]


def main(out):
    os.makedirs(out, exist_ok=True)
    paths = sorted(glob.glob(f"{MIDI_DIR}/*.mid"))
    if not paths:
        raise SystemExit(f"{MIDI_DIR}: no MIDI files (install openttd-openmsx)")
    for path in paths:
        name = os.path.splitext(os.path.basename(path))[0]
        wav, meta = f"{out}/{name}.wav", f"{out}/{name}.json"
        if os.path.exists(wav) and os.path.exists(meta):
            continue
        beats, downbeats, bpm, metre = beat_times(path)
        subprocess.run(["fluidsynth", "-ni", "-q", "-r", "22050", "-g", "0.6", "-F", wav + ".tmp", SOUNDFONT, path],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.replace(wav + ".tmp", wav)
        with open(meta, "w") as f:
            json.dump({"beats": [round(b, 5) for b in beats], "downbeats": downbeats, "bpm": round(bpm, 2),
                       "meter": metre}, f)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

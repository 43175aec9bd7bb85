#!/usr/bin/python3
"""Real compositions with exactly known beats, for the beat tracker's and the bars' tests.

Renders every MIDI file of one Debian package to a 22050 Hz WAV with fluidsynth and the
TimGM6mb General MIDI soundfont, and writes each piece's beat times from its own tempo map:
one beat per quarter note (MIDI's ticks_per_beat), from the first quarter at or before the
first note to the last note, and its downbeats (bar starts) from its time-signature map.
The collections (--set):

  openmsx  openttd-openmsx: 31 pieces by several composers (ragtime, blues, swing, jazz, pop
           and marches, 60-200 BPM, 4/4, 3/4, 5/4, 6/4). The default.
  blupi    planetblupi-music-midi: the 10 pieces of the game Planet Blupi (band arrangements,
           96-140 BPM, 4/4). Their files loop for 10-28 minutes; each is cut at 150 s. The
           later six play every note a few ticks after the grid (17-22 of 192): each
           piece's grid is moved by its notes' offset within a sixteenth (grid_offset), so
           the beats lie where its notes are.

Usage: /usr/bin/python3 tools/midi_songs.py [--set openmsx|blupi] OUTDIR
Writes OUTDIR/NAME.wav and OUTDIR/NAME.json ({"beats", "downbeats", "bpm", "meter"}) per piece, and
skips pieces already rendered. Needs the Debian packages of the set, fluidsynth,
timgm6mb-soundfont and python3-mido (tools/setup installs them).
"""
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

import mido

# name: (folder of MIDI files, package, prefix of the pieces' names, seconds kept (None: all),
# whether the notes sit off the grid by a constant few ticks)
SETS = {
    "openmsx": ("/usr/share/games/openttd/baseset/openmsx", "openttd-openmsx", "", None, False),
    "blupi": ("/usr/share/planetblupi/music", "planetblupi-music-midi", "blupi_", 150.0, True),
}
SOUNDFONT = "/usr/share/sounds/sf2/TimGM6mb.sf2"


def seconds_of(tempos, tpb):
    """Tick -> seconds under a sorted tempo map (MIDI's default 500000 µs per quarter until its first set_tempo)."""
    def seconds(tick):
        tempo, at, s = 500000, 0, 0.0
        for t, value in tempos:
            if t >= tick:
                break
            s += (t - at) * tempo / tpb / 1e6
            at, tempo = t, value
        return s + (tick - at) * tempo / tpb / 1e6
    return seconds


def grid_offset(notes, tpb):
    """The notes' offset from the sixteenths' grid, in ticks (early ones negative): the
    commonest offset within a sixteenth, refined by the circular mean of the notes within an
    eighth of a sixteenth of it (humanised timing spreads them; triplets lie elsewhere)."""
    sixteenth = max(1, tpb // 4)
    residues = [t % sixteenth for t in notes]
    mode = max(set(residues), key=residues.count)
    near = [r for r in residues if min((r - mode) % sixteenth, (mode - r) % sixteenth) <= sixteenth / 8]
    angle = [2 * math.pi * r / sixteenth for r in near]
    return round(math.atan2(sum(map(math.sin, angle)), sum(map(math.cos, angle))) / (2 * math.pi) * sixteenth)


def timed(track):
    """A track's messages with their absolute ticks."""
    tick = 0
    for msg in track:
        tick += msg.time
        yield tick, msg


def events(mid):
    """The file's tempo changes (sorted (tick, µs per quarter)), time signatures ((tick, "n/d"))
    and note-on ticks, over all its tracks."""
    tempos, metres, notes = [], [], []
    for track in mid.tracks:
        for tick, msg in timed(track):
            if msg.type == "set_tempo":
                tempos.append((tick, msg.tempo))
            elif msg.type == "time_signature":
                metres.append((tick, f"{msg.numerator}/{msg.denominator}"))
            elif msg.type == "note_on" and msg.velocity > 0:
                notes.append(tick)
    return sorted(tempos), metres, notes


def beat_times(path, keep_seconds=None, shifted=False):
    """Quarter-note times in seconds from the file's merged tempo map (within keep_seconds; on
    the notes' grid_offset when `shifted`), its downbeats, and its first tempo and metre."""
    mid = mido.MidiFile(path)
    tpb = mid.ticks_per_beat
    tempos, metres, notes = events(mid)
    seconds = seconds_of(tempos, tpb)
    if keep_seconds is not None:
        notes = [t for t in notes if seconds(t) <= keep_seconds]
    if not notes:
        raise SystemExit(f"{path}: no notes")
    offset = grid_offset(notes, tpb) if shifted else 0
    first, last = min(notes), max(notes)
    # From the quarter at or before the first note (the grid's first at tick 0 or after) to the last.
    beats = [seconds(offset + k * tpb) for k in range(max((first - offset) // tpb, -(offset // tpb)), (last - offset) // tpb + 1)]
    bpm = 60e6 / (tempos[0][1] if tempos else 500000)
    downbeats = bar_starts(metres, tpb, first, last, offset, seconds)
    return beats, downbeats, bpm, (min(metres)[1] if metres else "4/4")


def bar_starts(metres, tpb, first, last, offset, seconds):
    """Downbeat times: bars of each time signature (4/4 until the first one) from its tick on
    (plus the grid's offset), those within the beats' span (from the quarter at or before the first note)."""
    changes = sorted((tick, sig) for tick, sig in metres) or [(0, "4/4")]
    if changes[0][0] > 0:
        changes.insert(0, (0, "4/4"))
    ticks = []
    for i, (tick, sig) in enumerate(changes):
        num, den = (int(x) for x in sig.split("/"))
        bar = num * tpb * 4 // den
        end = changes[i + 1][0] if i + 1 < len(changes) else last + 1
        ticks += range(tick + offset, end + offset, bar)
    lo = (first - offset) // tpb * tpb + offset
    return [round(seconds(t), 5) for t in ticks if max(0, lo) <= t <= last]


def cut(mid, keep_seconds, path):
    """Writes to `path` the file's events up to keep_seconds, every track ending there."""
    seconds = seconds_of(events(mid)[0], mid.ticks_per_beat)
    out = mido.MidiFile(type=mid.type, ticks_per_beat=mid.ticks_per_beat)
    end = max(tick for track in mid.tracks for tick, _ in timed(track) if seconds(tick) <= keep_seconds)
    for track in mid.tracks:
        kept, at = mido.MidiTrack(), 0
        for tick, msg in timed(track):
            if tick > end:
                break
            if msg.type != "end_of_track":
                kept.append(msg.copy(time=tick - at))
                at = tick
        # Notes held across the cut would sound for ever (fluidsynth renders until all are silent).
        for channel in range(16):
            kept.append(mido.Message("control_change", channel=channel, control=123, value=0, time=end - at))
            at = end
        kept.append(mido.MetaMessage("end_of_track", time=0))
        out.tracks.append(kept)
    out.save(path)


def main(args):
    name_of_set = "openmsx"
    if len(args) == 3 and args[0] == "--set":
        name_of_set, args = args[1], args[2:]
    if len(args) != 1 or name_of_set not in SETS:
        sys.exit(__doc__)
    out = args[0]
    folder, package, prefix, keep_seconds, shifted = SETS[name_of_set]
    os.makedirs(out, exist_ok=True)
    paths = sorted(glob.glob(f"{folder}/*.mid"))
    if not paths:
        raise SystemExit(f"{folder}: no MIDI files (install {package})")
    for path in paths:
        name = prefix + os.path.splitext(os.path.basename(path))[0]
        wav, meta = f"{out}/{name}.wav", f"{out}/{name}.json"
        if os.path.exists(wav) and os.path.exists(meta):
            continue
        beats, downbeats, bpm, metre = beat_times(path, keep_seconds, shifted)
        with tempfile.TemporaryDirectory() as scratch:
            source = path
            if keep_seconds is not None:
                source = f"{scratch}/cut.mid"
                cut(mido.MidiFile(path), keep_seconds, source)
            subprocess.run(["fluidsynth", "-ni", "-q", "-r", "22050", "-g", "0.6", "-F", wav + ".tmp", SOUNDFONT, source],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.replace(wav + ".tmp", wav)
        with open(meta, "w") as f:
            json.dump({"beats": [round(b, 5) for b in beats], "downbeats": downbeats, "bpm": round(bpm, 2),
                       "meter": metre}, f)


if __name__ == "__main__":
    main(sys.argv[1:])

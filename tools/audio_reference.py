#!/usr/bin/python3
"""Independent numpy/scipy reference of dancenet's audio analysis (docs/audio.md).

Written from the published definitions (librosa's conventions for the STFT, Slaney mel,
power_to_db, MFCC, delta and chroma; Ellis 2007 for the tempo; docs/audio.md's second-order
DP for the beats, at one tempo per song), vectorised in numpy, sharing no code with the C++
module. Two uses:

  audio_reference.py fixtures OUTDIR   writes the test signals (16-bit WAV) and the features
                                       this script computes for them (JSON) into OUTDIR
  audio_reference.py bench FILE.wav    decode + resample + features + beats of FILE, prints
                                       {"ms": wall time, "frames": T, "tempo_bpm", "beats": [s...]}

Run with Debian's /usr/bin/python3 (python3-numpy, python3-scipy).
"""
import json
import sys
import time

import numpy as np
import scipy.io.wavfile
import scipy.signal

SR, NFFT, HOP, NMELS, NMFCC = 22050, 2048, 512, 40, 13
FPS = SR / HOP


# ---- spectra ---------------------------------------------------------------------------
def power_spectrogram(y):
    y = np.pad(y.astype(np.float64), NFFT // 2)
    n = 1 + (len(y) - NFFT) // HOP
    idx = np.arange(NFFT)[None, :] + HOP * np.arange(n)[:, None]
    win = scipy.signal.get_window("hann", NFFT, fftbins=True)
    frames = y[idx] * win
    return np.abs(np.fft.rfft(frames, axis=1)) ** 2, frames


def hz_to_mel(f):
    f = np.asarray(f, dtype=np.float64)
    lin = f / (200.0 / 3)
    log = 15.0 + np.log(np.maximum(f, 1e-300) / 1000.0) / (np.log(6.4) / 27.0)
    return np.where(f >= 1000.0, log, lin)


def mel_to_hz(m):
    m = np.asarray(m, dtype=np.float64)
    return np.where(m >= 15.0, 1000.0 * np.exp(np.log(6.4) / 27.0 * (m - 15.0)), m * 200.0 / 3)


def mel_filters():
    fft_f = np.linspace(0, SR / 2, NFFT // 2 + 1)
    edges = mel_to_hz(np.linspace(0, hz_to_mel(SR / 2), NMELS + 2))
    lower = (fft_f[None, :] - edges[:-2, None]) / (edges[1:-1] - edges[:-2])[:, None]
    upper = (edges[2:, None] - fft_f[None, :]) / (edges[2:] - edges[1:-1])[:, None]
    w = np.maximum(0, np.minimum(lower, upper))
    return w * (2.0 / (edges[2:] - edges[:-2]))[:, None]


def chroma_filters():
    f = np.arange(1, NFFT) * SR / NFFT
    bins = 12 * np.log2(f / (440.0 / 16))
    bins = np.concatenate([[bins[0] - 18.0], bins])
    width = np.concatenate([np.maximum(np.diff(bins), 1.0), [1.0]])
    d = bins[None, :] - np.arange(12)[:, None]
    d = np.mod(d + 6 + 120, 12) - 6
    w = np.exp(-0.5 * (2 * d / width[None, :]) ** 2)
    w /= np.sqrt((w ** 2).sum(axis=0, keepdims=True))
    w *= np.exp(-0.5 * ((bins / 12 - 5.0) / 2.0) ** 2)[None, :]
    return np.roll(w, -3, axis=0)[:, : NFFT // 2 + 1]


def power_to_db(s, top_db=80.0):
    db = 10 * np.log10(np.maximum(1e-10, s))
    return np.maximum(db, db.max() - top_db)


def dct_ortho(x, n):
    N = x.shape[1]
    k = np.arange(n)[:, None]
    basis = np.cos(np.pi * k * (2 * np.arange(N)[None, :] + 1) / (2 * N)) * np.sqrt(2.0 / N)
    basis[0] /= np.sqrt(2.0)
    return x @ basis.T


def delta(x, order):
    # savgol_filter(..., mode="interp") along time, as librosa.feature.delta does
    return scipy.signal.savgol_filter(x, 9, order, deriv=order, axis=0, mode="interp")


def onset_strength(log_mel):
    flux = np.maximum(0, np.diff(log_mel, axis=0)).mean(axis=1)
    return np.concatenate([np.zeros(2), flux])[: len(log_mel)]


def with_loudness(db, magnitude, weight=0.75):
    """The beat envelope: the dB onset envelope plus `weight` times its magnitude twin scaled
    to the same RMS (BeatOptions::loudness_weight)."""
    rms = np.sqrt((magnitude ** 2).mean())
    return db + weight * np.sqrt((db ** 2).mean()) / rms * magnitude if rms > 0 else db


def analyse(y):
    power, frames = power_spectrogram(y)
    log_mel = power_to_db(power @ mel_filters().T)
    mfcc = dct_ortho(log_mel, NMFCC)
    energy = np.log(1e-10 + (frames ** 2).sum(axis=1))
    chroma = power @ chroma_filters().T
    peak = chroma.max(axis=1, keepdims=True)
    chroma = chroma / np.where(peak > 0, peak, 1.0)
    feats = np.hstack([mfcc, delta(mfcc, 1), delta(mfcc, 2), energy[:, None], chroma])
    return log_mel, feats, onset_strength(log_mel), onset_strength(log_mel[:, :25])


# ---- tempo (Ellis 2007) and beats (a second-order DP) ------------------------------------
def tempo(onset, prior_bpm=120.0, octaves=1.0, lo_bpm=30.0, hi_bpm=205.0):
    win = int(8.0 * FPS)
    T = len(onset)
    hann = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(win) / win)
    padded = np.concatenate([np.zeros(win), onset, np.zeros(win)])
    acc, used = np.zeros(win), 0
    for c in range(0, max(T, 1), int(round(FPS))):
        seg = padded[win + c - win // 2: win + c - win // 2 + win] * hann
        ac = np.correlate(seg, seg, mode="full")[win - 1:]
        if ac[0] > 1e-12:
            acc += ac / ac[0]
            used += 1
    if used == 0:
        return 0.0, 0.0
    ac = acc / used
    lag_lo = max(1, int(np.ceil(60 * FPS / hi_bpm)))
    lag_hi = min(win - 1, int(np.floor(60 * FPS / lo_bpm)))
    lags = np.arange(lag_lo, lag_hi + 1)
    tps = np.zeros(3 * win + 2)
    tps[lags] = np.exp(-0.5 * (np.log2(60 * FPS / lags / prior_bpm) / octaves) ** 2) * np.maximum(0, ac[lags])
    duple = tps[lags] + 0.5 * tps[2 * lags] + 0.25 * (tps[2 * lags - 1] + tps[2 * lags + 1])
    triple = tps[lags] + (tps[3 * lags] + tps[3 * lags - 1] + tps[3 * lags + 1]) / 3
    score = np.maximum(duple, triple)
    i = int(np.argmax(score))
    best = lags[i]
    period = float(best)
    if 0 < i < len(lags) - 1:
        a, b, c = score[i - 1], score[i], score[i + 1]
        den = a - 2 * b + c
        if den < 0:
            period += np.clip(0.5 * (a - c) / den, -0.5, 0.5)
    med = np.median(ac[lags])
    peak = max(ac[m * best] for m in (1, 2, 3) if m * best < win)
    clarity = np.clip((peak - med) / max(1e-9, 1 - med), 0, 1)
    return 60 * FPS / period, clarity


def track_at(onset, period, tightness, continuity):
    """The second-order beat DP at a fixed period (frames) over the sd-normalised envelope,
    trimmed: a beat with interval d back to the previous one, whose own interval was e, pays
    tightness*log(d/period)^2 + continuity*log(d/e)^2 (Ellis's DP is continuity 0)."""
    T = len(onset)
    p = max(1, int(round(period)))
    g = np.exp(-0.5 * (np.arange(-p, p + 1) * 32.0 / period) ** 2)
    local = np.convolve(onset, g, mode="same")
    far, near = int(round(2 * period)), max(1, int(round(period / 2)))
    d = np.arange(near, far + 1)
    anchor = -tightness * np.log(d / period) ** 2
    change = -continuity * (np.log(d)[:, None] - np.log(d)[None, :]) ** 2  # [d, e]
    score = np.full((T, len(d)), -np.inf)  # score of a beat at t with interval d
    link = np.zeros((T, len(d)), dtype=int)  # index of the previous interval e, -1: none
    cum = np.zeros(T)
    start = np.zeros(T, dtype=bool)  # before the music starts nothing links back
    music = False
    lmax = local.max()
    for t in range(T):
        prev = t - d
        best = np.zeros(len(d))
        arg = -np.ones(len(d), dtype=int)
        ok = prev >= 0
        chain = ok & start[np.maximum(prev, 0)]
        best[chain] = cum[prev[chain]]
        linked = ok & ~chain
        if linked.any():
            c = score[prev[linked]] + change[linked]
            arg[linked] = c.argmax(axis=1)
            best[linked] = c.max(axis=1)
        score[t] = local[t] + best + anchor
        link[t] = arg
        cum[t] = score[t].max()
        music = music or local[t] >= 0.01 * lmax
        start[t] = not music
    start_last = max(0, T - 1 - int(np.floor(2 * period + 0.5)))  # the best score in the last two periods
    b = [start_last + int(cum[start_last:].argmax())]
    j = int(score[b[0]].argmax())
    while not start[b[-1]] and b[-1] - d[j] >= 0:
        e = link[b[-1], j]
        b.append(b[-1] - int(d[j]))
        if e < 0:
            break
        j = e
    b = np.array(b[::-1])
    h = [0.0, 0.5, 1.0, 0.5, 0.0]  # the end beats' sums scaled by the weight they lack
    centred = lambda x: np.convolve(x, h)[2: 2 + len(x)]  # "same", also for fewer than 5 beats
    smooth = 2.0 * centred(local[b]) / centred(np.ones(len(b)))
    thr = 0.5 * np.sqrt((smooth ** 2).mean())
    valid = np.flatnonzero(smooth > thr)
    return b[valid.min(): valid.max() + 1] if len(valid) else b[:0]


def typical_log_ratio(over, under):
    """The median of log((over + f) / (under + f)), f a tenth of the mean of both (NaN when both are silent)."""
    over, under = np.asarray(over, dtype=np.float64), np.asarray(under, dtype=np.float64)
    m = (over.mean() + under.mean()) / 2 if len(over) else 0.0
    return float(np.sort(np.log((over + 0.1 * m) / (under + 0.1 * m)))[len(over) // 2]) if m > 0 else float("nan")


def peak_of(env, x):
    """An envelope's peak within ±2 frames of frame x (0 past the end), as peak_near in C++."""
    return env[max(0, x - 2): x + 3].max() if x < len(env) else 0.0


def bass_side(bass, first, period, last, ratio):
    """The side (0: the points first + q·period, 1: halfway between) whose bass is typically
    `ratio` times the other's, or -1 (bass_side in C++)."""
    even, odd, q = [], [], 0
    while first + q * period + period / 2 <= last + 1:
        x, y = int(np.floor(first + q * period + 0.5)), int(np.floor(first + q * period + period / 2 + 0.5))
        if x >= 0 and y < len(bass):
            even.append(peak_of(bass, x))
            odd.append(peak_of(bass, y))
        q += 1
    r = typical_log_ratio(odd, even)
    return 1 if r > np.log(ratio) else 0 if r < -np.log(ratio) else -1


def beats(onset, accent, tightness=10.0, continuity=200.0, min_clarity=0.08, min_p90=0.4, subdivision=0.35,
          subdivision_between=0.35, halfway=0.35, swing=2.5, swing_window=64, swing_floor=0.3, max_bpm=205.0, between_ratio=0.12,
          between_min_bpm=60.0, bass=None, bass_phase=1.3, phase_grid=0.7, phase_min_beats=8):
    onset = np.asarray(onset, dtype=np.float64)
    T = len(onset)
    sd = onset.std(ddof=1) if T > 1 else 0
    if T < 4 or not sd > 1e-9 or not np.partition(onset, int(0.9 * T))[int(0.9 * T)] > min_p90:
        return 0.0, []
    bpm, clarity = tempo(onset, hi_bpm=max_bpm)
    if bpm <= 0 or clarity < min_clarity:
        return 0.0, []
    b = track_at(onset / sd, 60 * FPS / bpm, tightness, continuity)
    peak = lambda x: peak_of(accent, x)
    if len(b) >= 8:
        peaks = np.array([peak(x) for x in b])
        mid = np.sort([peak((x + y) // 2) for x, y in zip(b[:-1], b[1:])])
        even, odd = peaks[0::2].mean(), peaks[1::2].mean()
        # The onset envelope between the beats (at the half or either third) against its mean
        # on them (infinite where the beats have no onset: nothing to compare with).
        onset_at = lambda x: peak_of(onset, x)
        gap = np.diff(b)
        on = np.mean([onset_at(x) for x in b])
        between = max(np.mean([onset_at(x + int(np.floor(f * g + 0.5))) for x, g in zip(b[:-1], gap)])
                      for f in (1 / 3, 0.5, 2 / 3)) / on if on > 0 else np.inf
        thirds = np.array([peaks[k::3].mean() for k in range(3)])
        triple = 1 - thirds.min() / max(1e-12, thirds.max())
        duple = 1 - min(even, odd) / max(1e-12, max(even, odd))
        if peaks.mean() > 0 and 2 * bpm <= max_bpm and mid[len(mid) // 4] >= halfway * peaks.mean():
            bpm *= 2
            b = track_at(onset / sd, 60 * FPS / bpm, tightness, continuity)
        elif bpm / 2 >= 30 and min(even, odd) < subdivision * max(even, odd) and between < subdivision_between:
            b = b[0::2] if even >= odd else b[1::2]
            bpm /= 2
        elif bpm / 2 >= between_min_bpm and triple <= duple and between < between_ratio:
            # Nothing between the beats, unless they group in threes: track again at half the tempo.
            bpm /= 2
            b = track_at(onset / sd, 60 * FPS / bpm, tightness, continuity)
    if len(b) >= 8:  # swing: on the swung off-beat, the beat is a third of the way on
        gap = np.diff(b)

        def swung(lo, hi, bar):  # over the intervals starting at beats lo .. hi-2
            part = lambda f: np.mean([peak(x + int(np.floor(f * g + 0.5))) for x, g in zip(b[lo:hi - 1], gap[lo:hi - 1])])
            return part(1 / 3) > 0 and part(1 / 3) >= bar * part(2 / 3) and part(1 / 3) >= swing_floor * part(0)

        song = swung(0, len(b), swing)
        sections = max(1, int(np.floor(len(b) / max(8, swing_window) + 0.5)))
        shift = np.floor(np.append(gap, gap[-1]) / 3 + 0.5).astype(int)
        move = np.zeros(len(b), dtype=bool)
        for k in range(sections):  # each section of about swing_window beats on its own
            lo, hi = k * len(b) // sections, (k + 1) * len(b) // sections
            move[lo:hi] = swung(lo, hi, np.sqrt(swing) if song else swing)
        b = b + np.where(move, shift, 0)
        b = b[b < len(accent)]
    min_run = max(1, phase_min_beats)
    if phase_grid > 0 and len(b) >= max(3, 2 * min_run):  # one phase: runs that slid half a beat move back
        periods = (b[-1] - b[0]) / (len(b) - 1) * (1 + 1e-4 * np.arange(-300, 301))
        z = np.exp(4j * np.pi * (b - b[0])[None, :] / periods[:, None]).mean(axis=1)
        k = int(np.argmax(np.abs(z)))
        if abs(z[k]) >= phase_grid:
            p = periods[k]
            halves = 2 * ((b - b[0]) / p - np.angle(z[k]) / (4 * np.pi))
            nearest = np.floor(halves + 0.5).astype(int)
            side = np.where(np.abs(halves - nearest) <= 0.25, nearest & 1, -1)  # -1: mid-slide, on neither side
            fewer = 0 if (side == 0).sum() < (side == 1).sum() else 1
            wrong = fewer
            if bass is not None and bass_phase > 0 and 4 * (side == fewer).sum() >= (side >= 0).sum():
                told = bass_side(bass, b[0] + np.angle(z[k]) / (4 * np.pi) * p, p, b[-1], bass_phase)
                wrong = 1 - told if told >= 0 else fewer
            fate = np.zeros(len(b), dtype=int)  # 0 kept, 1 moved half a period, -1 dropped
            i = 0
            while i < len(b):  # a run: from a beat on the wrong side, over it and mid-slide beats, at steady intervals
                if side[i] != wrong:
                    i += 1
                    continue
                end, on_side = i + 1, 1
                while end < len(b) and side[end] != 1 - wrong and abs(b[end] - b[end - 1] - p) <= 0.25 * p:
                    on_side += int(side[end] == wrong)
                    end += 1
                while side[end - 1] == -1:
                    end -= 1
                if on_side >= min_run:
                    fate[i:end] = np.where(side[i:end] == wrong, 1, -1)
                    lo, hi = i - 1, end
                    while lo >= 0 and side[lo] == -1:
                        fate[lo], lo = -1, lo - 1
                    while hi < len(b) and side[hi] == -1:
                        fate[hi], hi = -1, hi + 1
                i = end
            if (fate == 1).any():
                placed = sorted((x + (int(np.floor(p / 2 + 0.5)) if f == 1 else 0), f == 1) for x, f in zip(b, fate) if f >= 0)
                out, last_moved = [], False
                for x, moved in placed:
                    if x >= len(accent):
                        continue
                    if out and x - out[-1] < p / 2:  # two beats in one: keep the unmoved one
                        if last_moved and not moved:
                            out[-1], last_moved = x, False
                        continue
                    if out and x - out[-1] > 1.5 * p and np.any((b > out[-1]) & (b < x)):  # a gap where beats were
                        gaps, start = int(np.floor((x - out[-1]) / p + 0.5)), out[-1]
                        out += [start + int(np.floor(q * (x - start) / gaps + 0.5)) for q in range(1, gaps)]
                    out.append(x)
                    last_moved = moved
                b = np.array(out, dtype=int)
    if bass is not None and bass_phase > 0 and len(b) >= 8:  # bass phase: the lowest bands' rise halfway
        on = [peak_of(bass, x) for x in b[:-1]]
        half = [peak_of(bass, (x + y) // 2) for x, y in zip(b[:-1], b[1:])]
        if typical_log_ratio(half, on) > np.log(bass_phase):
            last = b[-1] + (b[-1] - b[-2]) // 2
            b = (b[:-1] + b[1:]) // 2
            if last < len(bass):
                b = np.append(b, last)
    if len(b) < 2:  # one beat has no interval: no pulse
        return 0.0, []
    return bpm, (b * HOP / SR).tolist()


# ---- the committed test signals -----------------------------------------------------------
def test_signals():
    rng = np.random.default_rng(7)
    t = np.arange(int(1.5 * SR)) / SR
    chirp = 0.3 * scipy.signal.chirp(t, 100, t[-1], 6000, method="logarithmic") + 0.05 * rng.standard_normal(len(t))
    triad = np.zeros(len(t))
    for k, start in enumerate([0.1, 0.6, 1.1]):
        u = np.clip(t - start, 0, None)
        env = (t >= start) * np.exp(-u / 0.4)
        for midi in (60 + k, 64 + k, 67 + k):
            triad += 0.15 * env * np.sin(2 * np.pi * 440 * 2 ** ((midi - 69) / 12) * u)
    drums = np.zeros(len(t))
    for k, start in enumerate(np.arange(0.05, 1.5, 0.25)):
        u = np.clip(t - start, 0, None)
        on = t >= start
        if k % 2 == 0:
            drums += on * 0.6 * np.exp(-u / 0.1) * np.sin(2 * np.pi * (50 * u + 100 * 0.03 * (1 - np.exp(-u / 0.03))))
        else:
            drums += on * 0.3 * np.exp(-u / 0.06) * rng.standard_normal(len(t))
    return {"chirp_noise": chirp, "triads": triad, "drums": drums}


def to_pcm16(x):
    return np.clip(np.round(x * 32767), -32768, 32767).astype(np.int16)


def fixtures(outdir):
    for name, x in test_signals().items():
        pcm = to_pcm16(x)
        scipy.io.wavfile.write(f"{outdir}/{name}.wav", SR, pcm)
        log_mel, feats, onset, _ = analyse(pcm.astype(np.float64) / 32768.0)
        rounded = lambda a: [float(f"{v:.7g}") for v in np.ravel(a)]
        with open(f"{outdir}/{name}.json", "w") as f:
            json.dump({"frames": int(feats.shape[0]), "log_mel": rounded(log_mel), "features": rounded(feats),
                       "onset": rounded(onset)}, f, separators=(",", ":"))


def bench(path):
    t0 = time.perf_counter()
    rate, data = scipy.io.wavfile.read(path)
    x = data.astype(np.float32) / 32768.0 if data.dtype == np.int16 else data.astype(np.float32)
    if x.ndim == 2:
        x = x.mean(axis=1)
    if rate != SR:
        g = np.gcd(rate, SR)
        x = scipy.signal.resample_poly(x, SR // g, rate // g)
    log_mel, feats, onset, accent = analyse(x)
    magnitude = 10.0 ** (log_mel / 20.0)
    bpm, b = beats(with_loudness(onset, onset_strength(magnitude)), with_loudness(accent, onset_strength(magnitude[:, :25])),
                   bass=onset_strength(magnitude[:, :2]))
    ms = (time.perf_counter() - t0) * 1000
    print(json.dumps({"ms": ms, "frames": int(feats.shape[0]), "tempo_bpm": bpm, "beats": b}))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "fixtures":
        fixtures(sys.argv[2])
    elif len(sys.argv) == 3 and sys.argv[1] == "bench":
        bench(sys.argv[2])
    else:
        sys.exit(__doc__)

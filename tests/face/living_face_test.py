#!/usr/bin/env python3
"""The living face measured on the stream, by a reader of its own.

    living_face_test.py FAPGEN WORK

Generates a 10-minute utterance (the bundled example's PWs in random order, with random
arousal, stress marks, syllable lengths and pauses, as an annotation and Audacity labels),
synthesizes it with `--living`, reads the .fap text itself and checks, against the timing:

- the blink rate lies in Doughty's 10.5-32.5/min and near 26/min (the default at mean arousal 0.5),
- most blinks fall in pauses or at PW boundaries (at least 60 %),
- every blink closes both eyes (FAP 19 + 21 and 20 + 22 at least 1024) for a frame or more, and
  no two closures come closer than the minimum gap (600 ms, less a frame of measuring),
- every brow raise peaks within a stressed syllable or the first syllable of a PW of arousal
  0.7 or more, and starts before that syllable,
- the blink rate rises with arousal (the same PWs at arousal 0.1 and 0.9),
- the same seed gives the same bytes, another seed other blinks,
- --living changes neither FAP 48 (`fapgen diff --only 48`) nor any lip FAP, and a layer's own
  option wins over it,
- the stream validates strictly for every player,
- `fapgen analyze --format json` counts the blinks and their places and the raises as this
  reader does.
"""
import json
import os
import random
import subprocess
import sys

FAPGEN, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
FPS = 25
MIN_GAP = 0.6
PAUSE_MIN = 0.150
WINDOW = 0.100
LIP_FAPS = list(range(3, 14)) + [16, 17] + list(range(51, 61))

# The bundled example's PWs but 最受歡迎 (the stress lexicon stresses 最; here only '*' does).
PWS = [
    ("太平山頂", ["taai3", "ping4", "saan1", "ding2"]),
    ("是香港", ["si6", "hoeng1", "gong2"]),
    ("名勝景點", ["ming4", "sing3", "ging2", "dim2"]),
    ("登臨其間", ["dang1", "lam4", "kei4", "gaan1"]),
    ("可俯瞰", ["ho2", "fu2", "ham3"]),
    ("山下", ["saan1", "haa6"]),
    ("鱗次櫛比", ["leon4", "ci3", "zit3", "bei2"]),
]

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("FAIL:", message)


def generate(seconds, seed, arousal=None):
    """PWs as (arousal, [(start, end, stressed)]) with the files; times in seconds."""
    rng = random.Random(seed)
    words = []
    t = 0.3
    pw_lines, labels = [], [(0.0, 0.3, "sil")]
    while t < seconds:
        text, syllables = rng.choice(PWS)
        a = arousal if arousal is not None else rng.choice([0, 0.5, 1])
        p = rng.choice([0, 1])
        stressed = rng.randrange(len(syllables)) if rng.random() < 0.4 else -1
        timed = []
        written = []
        for i, s in enumerate(syllables):
            d = round(rng.uniform(0.15, 0.30), 3)
            timed.append((t, t + d, i == stressed))
            labels.append((t, t + d, s))
            written.append(s + ("*" if i == stressed else ""))
            t = round(t + d, 3)
        words.append((a, timed))
        pw_lines.append(f"{text} {p} {a} {' '.join(written)}")
        r = rng.random()
        if r < 0.25:
            d = round(rng.uniform(0.05, 0.12), 3)
            labels.append((t, t + d, "sp"))
            t = round(t + d, 3)
        elif r < 0.40:
            d = round(rng.uniform(0.2, 0.8), 3)
            labels.append((t, t + d, "sil"))
            t = round(t + d, 3)
    labels.append((t, t + 0.5, "sil"))
    end = t + 0.5
    return words, end, "\n".join(pw_lines) + "\n", "".join(
        f"{a:.6f}\t{b:.6f}\t{l}\n" for a, b, l in labels)


def write_inputs(name, words_files):
    words, end, pw, txt = words_files
    with open(os.path.join(WORK, name + ".pw"), "w", encoding="utf-8") as f:
        f.write(pw)
    with open(os.path.join(WORK, name + ".txt"), "w", encoding="utf-8") as f:
        f.write(txt)
    return words, end


def synth(name, out, *options):
    path = os.path.join(WORK, out)
    subprocess.run([FAPGEN, "synth", "--pw", os.path.join(WORK, name + ".pw"), "--timing",
                    os.path.join(WORK, name + ".txt"), "-o", path, "--name", "living.fap",
                    "--timing-format", "audacity", "-q", *options], check=True)
    return path


def read_fap(path):
    """Frames as dicts FAP -> value, from the text itself."""
    with open(path, encoding="ascii") as f:
        lines = f.read().split("\n")
    header = lines[0].split()
    count = int(header[3])
    frames = []
    for i in range(count):
        mask = lines[1 + 2 * i].split()
        data = lines[2 + 2 * i].split()
        assert len(mask) == 68 and int(data[0]) == i, (path, i)
        values, j = {}, 1
        for fap in range(1, 69):
            if mask[fap - 1] == "1":
                n = 4 if fap == 1 else 6 if fap == 2 else 1
                values[fap] = [int(x) for x in data[j:j + n]] if n > 1 else int(data[j])
                j += n
        frames.append(values)
    return frames


def blinks_of(frames):
    """(first, last, closed_first, closed_last) of each run of frames with a lid moved."""
    out = []
    k = 0
    def closure(f):
        return f.get(19, 0) + f.get(21, 0), f.get(20, 0) + f.get(22, 0)
    while k < len(frames):
        if max(closure(frames[k])) <= 0:
            k += 1
            continue
        first, closed = k, []
        while k < len(frames) and max(closure(frames[k])) > 0:
            if min(closure(frames[k])) >= 1024:
                closed.append(k)
            k += 1
        out.append((first, k - 1, closed[0] if closed else None, closed[-1] if closed else None))
    return out


def blink_time(b):
    first, last, c0, c1 = b
    return (c0 + c1) / 2 / FPS if c0 is not None else (first + last) / 2 / FPS


def speech_map(words, end):
    pauses, boundaries = [], []
    previous = 0.0
    for n, (_, timed) in enumerate(words):
        start = timed[0][0]
        if start - previous >= PAUSE_MIN - 1e-9:
            pauses.append((previous, start))
        elif n > 0:
            boundaries.append((previous + start) / 2)
        previous = timed[-1][1]
    pauses.append((previous, end))
    return pauses, boundaries


def place(t, pauses, boundaries, words):
    if any(a - WINDOW <= t < b + WINDOW for a, b in pauses):
        return "pause"
    if any(abs(t - b) <= WINDOW for b in boundaries):
        return "boundary"
    if any(s and a - WINDOW <= t < b for _, timed in words for a, b, s in timed):
        return "stressed"
    return "other"


def rate(frames, blinks):
    return len(blinks) / (len(frames) / FPS / 60)


# ---------------------------------------------------------------------------- the 10 minutes
words, end = write_inputs("ten", generate(600, 1))
living = synth("ten", "living.fap", "--living")
plain = synth("ten", "plain.fap")
frames = read_fap(living)
blinks = blinks_of(frames)
r = rate(frames, blinks)
print(f"{len(blinks)} blinks in {len(frames) / FPS / 60:.2f} min: {r:.1f}/min")
check(10.5 <= r <= 32.5, f"blink rate {r:.1f}/min outside 10.5-32.5")
check(20 <= r <= 32, f"blink rate {r:.1f}/min not near 26/min at mean arousal 0.5")

pauses, boundaries = speech_map(words, end)
places = [place(blink_time(b), pauses, boundaries, words) for b in blinks]
counts = {p: places.count(p) for p in ("pause", "boundary", "stressed", "other")}
print("blink places:", counts)
at_breaks = (counts["pause"] + counts["boundary"]) / max(1, len(blinks))
check(at_breaks >= 0.6, f"only {100 * at_breaks:.0f} % of blinks at pauses or boundaries")
check(counts["stressed"] > 0, "no blink on a stressed syllable")
check(counts["pause"] + counts["boundary"] > counts["stressed"] + counts["other"],
      "no more blinks at boundaries and pauses than inside words")

open_ones = [b for b in blinks if b[2] is None]
check(not open_ones, f"{len(open_ones)} blinks never close both eyes, first at frame "
      f"{open_ones[0][0] if open_ones else '-'}")
times = [blink_time(b) for b in blinks]
gaps = [b - a for a, b in zip(times, times[1:])]
print(f"smallest gap {min(gaps):.3f} s")
check(min(gaps) >= MIN_GAP - 1 / FPS, f"two blinks {min(gaps):.3f} s apart")
# The closing is faster than the opening: fewer frames from open to closed than back.
closing = sum(b[2] - b[0] for b in blinks)
opening = sum(b[1] - b[3] for b in blinks)
check(closing < opening, f"closing takes {closing} frames over all blinks, opening {opening}")


def brow_raises(frames):
    out, k = [], 0
    def raise_(f):
        return sum(f.get(fap, 0) for fap in range(31, 37)) / 6
    while k < len(frames):
        if raise_(frames[k]) <= 0:
            k += 1
            continue
        first, peak = k, k
        while k < len(frames) and raise_(frames[k]) > 0:
            if raise_(frames[k]) > raise_(frames[peak]):
                peak = k
            k += 1
        out.append((first, k - 1, peak, raise_(frames[peak])))
    return out


raises = brow_raises(frames)
stressed_total = sum(1 for _, timed in words for s in timed if s[2])
print(f"{len(raises)} brow raises, {stressed_total} stressed syllables")
check(len(raises) > 0.3 * stressed_total, "too few brow raises")
on_stressed = 0
for first, last, peak, size in raises:
    t = peak / FPS
    hit = None
    for a, timed in words:
        for i, (s0, s1, stressed) in enumerate(timed):
            if s0 <= t + 1e-9 < s1 and (stressed or (i == 0 and a >= 0.7)):
                hit = (s0, stressed, a)
    if hit is None:
        check(False, f"brow raise peaking at frame {peak} ({t:.3f} s) is on no stressed or "
              "high-arousal first syllable")
        continue
    on_stressed += hit[1]
    check(first / FPS < hit[0], f"brow raise of frame {peak} starts at frame {first}, not before "
          f"its syllable at {hit[0]:.3f} s")
check(on_stressed > 0, "no brow raise peaks within a stressed syllable")
# Larger with arousal: the mean raise at arousal 1 over the mean at 0.
by_arousal = {}
for first, last, peak, size in raises:
    t = peak / FPS
    for a, timed in words:
        if timed[0][0] <= t < timed[-1][1]:
            by_arousal.setdefault(a, []).append(size)
means = {a: sum(v) / len(v) for a, v in by_arousal.items()}
print("mean brow raise by arousal:", {a: round(m) for a, m in sorted(means.items())})
check(0 in means and 1 in means and means[1] > means[0], "brow raises do not grow with arousal")

# --living moves neither the head nor the lips.
diff = subprocess.run([FAPGEN, "diff", "--only", "48", "-q", plain, living],
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(diff.returncode == 0, "fapgen diff --only 48 finds a difference: " + diff.stdout[-300:])
plain_frames = read_fap(plain)
check(len(plain_frames) == len(frames), "the frame counts differ")
lip_changes = sum(1 for a, b in zip(plain_frames, frames)
                  for fap in LIP_FAPS if a.get(fap) != b.get(fap))
check(lip_changes == 0, f"{lip_changes} lip FAP values differ with --living")
check(not any(fap in f for f in plain_frames for fap in list(range(19, 23)) + list(range(31, 37))),
      "the stream without --living moves lids or brows")

# A layer's own option wins over --living.
no_blinks = read_fap(synth("ten", "no-blinks.fap", "--living", "--blink", "none"))
check(not any(19 in f for f in no_blinks), "--blink none --living still blinks")
check(any(31 in f for f in no_blinks), "--blink none --living has no brows")
# Each layer draws its own numbers: turning the blinks off leaves the brows as they were.
brows_of = lambda fs: [[f.get(fap) for fap in range(31, 37)] for f in fs]
check(brows_of(no_blinks) == brows_of(frames), "turning the blinks off changes the brows")

# Determinism.
with open(living, "rb") as f:
    living_bytes = f.read()
with open(synth("ten", "again.fap", "--living"), "rb") as f:
    check(f.read() == living_bytes, "the same seed gives other bytes")
other = blinks_of(read_fap(synth("ten", "seed2.fap", "--living", "--seed", "2")))
check([b[0] for b in other] != [b[0] for b in blinks], "another seed gives the same blinks")

# Every player reads it.
v = subprocess.run([FAPGEN, "validate", "--strict", living], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
check(v.returncode == 0, "validate --strict: " + v.stdout[-500:])

# analyze counts as this reader does.
a = subprocess.run([FAPGEN, "analyze", living, "--pw", os.path.join(WORK, "ten.pw"), "--timing",
                    os.path.join(WORK, "ten.txt"), "--timing-format", "audacity", "--format", "json"],
                   stdout=subprocess.PIPE, check=True, text=True)
face = json.loads(a.stdout)["face"]
check(len(face["blinks"]) == len(blinks), f"analyze finds {len(face['blinks'])} blinks, "
      f"this reader {len(blinks)}")
check(face["blink_places"] == counts, f"analyze places {face['blink_places']}, this reader "
      f"{counts}")
check(face["blinks_closed"] == len(blinks) - len(open_ones), "analyze's closed blinks differ")
check(abs(face["smallest_gap"] - min(gaps)) < 1e-6, "analyze's smallest gap differs")
check(len(face["raises"]) == len(raises), "analyze's brow raises differ")
check(face["raises_on_stressed"] == on_stressed, "analyze's raises on stressed syllables differ")

# --------------------------------------------------------------------- the rate and arousal
rates = {}
for arousal in (0.1, 0.9):
    name = f"arousal-{arousal}"
    w, e = write_inputs(name, generate(600, 1, arousal))
    f = read_fap(synth(name, name + ".fap", "--blink", "conversation"))
    rates[arousal] = rate(f, blinks_of(f))
print("blink rate by arousal:", {a: round(r, 1) for a, r in rates.items()})
check(rates[0.9] > rates[0.1] + 4, f"the blink rate does not rise with arousal: {rates}")
check(all(10.5 <= r <= 32.5 for r in rates.values()), f"a rate outside 10.5-32.5: {rates}")

sys.exit(1 if failures else 0)

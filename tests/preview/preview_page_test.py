#!/usr/bin/env python3
"""fapgen preview's page, tested from the outside.

  --case offline  the page (with audio and marks) names no URL but data: ones
  --case errors   a non-WAV --wav is refused at FILE:1:1 and no page is written
  --case fap      the example with its speech in headless Chromium: at frames this script picks
                  from the .fap text and the timing (head-pitch peak and trough, a bilabial
                  closure, an open vowel, a long pause), what the page drew equals the stream's
                  FAPs; the frame follows the audio's clock; the plot's cursor follows the frame;
                  nothing is logged as an error; no request leaves file: and data: URLs; a
                  screenshot is saved (--screenshot PATH also writes it there)
  --case face     a hand-written stream: head yaw and roll, eyelids and brows as drawn
  --case viseme   a FAP 1 stream (--lips viseme): the mouth drawn from the lip layer's viseme
                  shapes (read from `fapgen model`) closes on the bilabials, opens on the vowels
  --case living   the example with --living: every frame where the stream closes both eyes is
                  drawn with the lids meeting, lids at rest open, the brows as FAPs 33 and 34
                  raise them
  --case expression  the example with gaze, idle head and expression (--gaze saccades --idle sway
                     --expression fap): at the frames of the largest gaze, head yaw and roll, smile,
                     cheek lift, eye widening and brow lift, the pupils, head, lip corners, cheeks,
                     lids and brows drawn as the stream's FAPs; and --expression select (the third
                     PW made (0.5, 1)): FAP 2 shown by name and intensity, its joy and surprise drawn
                     on the corners and brows

The browser is driven over the Chrome DevTools protocol on --remote-debugging-pipe (file
descriptors 3 and 4, NUL-separated JSON), with the standard library only. The speech comes from
fapgen-speak (--speak) when it is built; otherwise this script writes a WAV of the utterance's
length itself with the wave module and uses the example's syllable timing.

Regenerate docs/images/preview-victoria-peak.png (from a build folder `build`):

  python3 tests/preview/preview_page_test.py --fapgen build/cli/fapgen \\
      --speak build/cli/speak/fapgen-speak --examples examples --chromium /usr/bin/chromium \\
      --case fap --work /tmp/preview-shot --screenshot docs/images/preview-victoria-peak.png
"""
import argparse
import base64
import fcntl
import json
import math
import os
import re
import select
import shutil
import subprocess
import sys
import time
import tomllib
import wave

AU_DEG = 1e-5 * 180.0 / math.pi


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        fail("{} exited {}:\n{}{}".format(" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r


# ----------------------------------------------------------------------------- the oracle

def read_fap(path):
    """{'fps', 'frames', 'values': {fap: {frame: value}}, 'visemes': {frame: (s1, s2, blend)},
    'expressions': {frame: (select1, intensity1, select2, intensity2)}}"""
    lines = [l.split() for l in open(path, encoding="utf-8")
             if l.strip() and not l.lstrip().startswith("#")]
    header = lines[0]
    out = {"fps": float(header[2]), "frames": 0, "values": {}, "visemes": {}, "expressions": {}}
    i = 1
    while i + 1 < len(lines):
        mask = [int(x) for x in lines[i][:68]]
        fields = lines[i + 1]
        k = int(fields[0])
        pos = 1
        for fap in range(1, 69):
            if not mask[fap - 1]:
                continue
            if fap == 1:
                out["visemes"][k] = tuple(int(x) for x in fields[pos:pos + 3])
                pos += 4
            elif fap == 2:
                out["expressions"][k] = tuple(int(x) for x in fields[pos:pos + 4])
                pos += 6
            else:
                out["values"].setdefault(fap, {})[k] = float(fields[pos])
                pos += 1
        out["frames"] = max(out["frames"], k + 1)
        i += 2
    return out


def read_textgrid(path, tier):
    """[(start, end, text)] of an interval tier of a Praat TextGrid (long text form)."""
    text = open(path, encoding="utf-8").read()
    for block in re.split(r"\n\s*item \[\d+\]:", text)[1:]:
        name = re.search(r'name = "([^"]*)"', block)
        if not name or name.group(1) != tier:
            continue
        return [(float(a), float(b), t) for a, b, t in
                re.findall(r'xmin = ([-0-9.e]+)\s+xmax = ([-0-9.e]+)\s+text = "([^"]*)"', block)]
    fail("{} has no tier {}".format(path, tier))


def read_audacity(path):
    out = []
    for line in open(path, encoding="utf-8"):
        parts = line.split("\t")
        if len(parts) >= 3:
            out.append((float(parts[0]), float(parts[1]), parts[2].strip()))
    return out


def frames_in(start, end, fps, frames, lead=0):
    """Frames k with k / fps in [start - lead frames, end)."""
    first = max(0, math.ceil((start * fps) - lead - 1e-9))
    return [k for k in range(first, frames) if k / fps < end - 1e-9]


# --------------------------------------------------------------------------- the browser

class Browser:
    """Chromium on --remote-debugging-pipe: commands on its fd 3, replies and events on fd 4."""

    def __init__(self, chromium, work):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        high_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
        high_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)

        def child():
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        profile = os.path.join(work, "profile")
        self.proc = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
             "--remote-debugging-pipe", "--user-data-dir=" + profile, "--no-first-run",
             "--no-default-browser-check", "--disable-extensions",
             "--autoplay-policy=no-user-gesture-required", "--window-size=1140,1000",
             "about:blank"],
            preexec_fn=child, close_fds=False, stdout=subprocess.DEVNULL,
            stderr=open(os.path.join(work, "chromium.log"), "w"))
        for fd in (to_browser_r, from_browser_w, high_r, high_w):
            os.close(fd)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def send(self, method, params=None, session=True, timeout=20):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self.receive(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    fail("{} failed: {}".format(method, reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def receive(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                fail("the browser did not answer in time")
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    fail("the browser closed its pipe")
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def wait_event(self, method, timeout=20):
        deadline = time.monotonic() + timeout
        for e in self.events:
            if e.get("method") == method:
                return e
        while True:
            e = self.receive(deadline)
            self.events.append(e)
            if e.get("method") == method:
                return e

    def evaluate(self, expression, await_promise=False):
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                           "awaitPromise": await_promise})
        if "exceptionDetails" in r:
            fail("{} threw: {}".format(expression, json.dumps(r["exceptionDetails"])[:800]))
        return r["result"].get("value")

    def open(self, url):
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)
        attached = self.send("Target.attachToTarget",
                             {"targetId": target["targetId"], "flatten": True}, session=False)
        self.session = attached["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            self.send(domain + ".enable")
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": 1140, "height": 1000, "deviceScaleFactor": 1, "mobile": False})
        self.navigate(url)

    def navigate(self, url):
        self.events = [e for e in self.events if e.get("method") != "Page.loadEventFired"]
        self.send("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")
        if self.evaluate("window.fapgen.ready.then(() => window.fapgen.isReady)", True) is not True:
            fail("fapgen.ready did not resolve to a ready page at " + url)

    def errors(self):
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.{}: {}".format(p["type"], [a.get("value") for a in p["args"]]))
            elif m == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p["exceptionDetails"])[:800])
            elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
                out.append("log: " + p["entry"].get("text", ""))
        return out

    def requests(self):
        return [e["params"]["request"]["url"] for e in self.events
                if e.get("method") == "Network.requestWillBeSent"]

    def screenshot(self, path):
        height = self.evaluate("Math.ceil(document.body.getBoundingClientRect().bottom)")
        shot = self.send("Page.captureScreenshot", {"format": "png", "clip": {
            "x": 0, "y": 0, "width": 1140, "height": height + 12, "scale": 1},
            "captureBeyondViewport": True})
        with open(path, "wb") as f:
            f.write(base64.b64decode(shot["data"]))

    def close(self):
        try:
            self.send("Browser.close", session=False, timeout=5)
        except SystemExit:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


# ------------------------------------------------------------------------------ the inputs

def speech(args, work):
    """(wav, timing path, phones [(start, end, label)]) for the example."""
    pw = os.path.join(args.examples, "victoria-peak.pw")
    wav = os.path.join(work, "vp.wav")
    if args.speak:
        grid = os.path.join(work, "vp.TextGrid")
        r = run([args.speak, "--pw", pw, "--wav", wav])
        with open(grid, "w", encoding="utf-8") as f:
            f.write(r.stdout)
        return wav, grid, read_textgrid(grid, "phones")
    # fapgen-speak is not built (no espeak-ng): a WAV of the utterance's length, written here,
    # with the example's syllable timing; each syllable's initial stands for its first phone.
    print("fapgen-speak is not built: a 220 Hz tone of the example's length, written here, "
          "stands for its speech")
    timing = os.path.join(args.examples, "victoria-peak.txt")
    syllables = read_audacity(timing)
    rate = 22050
    with wave.open(wav, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        n = int(syllables[-1][1] * rate) + rate // 2
        w.writeframes(b"".join(
            int(3000 * math.sin(2 * math.pi * 220 * i / rate)).to_bytes(2, "little", signed=True)
            for i in range(n)))
    phones = []
    for a, b, text in syllables:
        if text in ("sil", ""):
            phones.append((a, b, "sil"))
            continue
        # Jyutping: an initial over the syllable's first 30 %, then the final without its tone.
        initial, final = re.match(r"(ng|gw|kw|[bpmfdtnlgkhzcsjw]?)([a-z]*)", text).groups()
        split = a + 0.3 * (b - a) if initial else a
        if initial:
            phones.append((a, split, initial))
        phones.append((split, b, final))
    return wav, timing, phones


def synth(args, work, timing, extra, name):
    out = os.path.join(work, name)
    run([args.fapgen, "synth", "--pw", os.path.join(args.examples, "victoria-peak.pw"),
         "--timing", timing, "-o", out] + extra)
    return out


def preview(args, stream, out, extra):
    run([args.fapgen, "preview", stream, "-o", out] + extra)
    return out


# ------------------------------------------------------------------------------- the cases

URL_PATTERNS = [
    (re.compile(r"[A-Za-z][A-Za-z0-9+.-]*://"), "a scheme://"),
    (re.compile(r"""\b(?:src|href|xlink:href|action|poster|srcset)\s*=\s*(?!["']?data:)""",
                re.I), "a src/href not starting with data:"),
    (re.compile(r"""url\(\s*(?!["']?data:)""", re.I), "a url() not starting with data:"),
    (re.compile(r"@import", re.I), "@import"),
    (re.compile(r"\bfetch\s*\("), "fetch("),
    (re.compile(r"XMLHttpRequest"), "XMLHttpRequest"),
    (re.compile(r"\bimport\s*\("), "import("),
    (re.compile(r"createElementNS|navigator\.sendBeacon|new\s+(?:WebSocket|EventSource|Worker)"),
     "a network or namespace API"),
    (re.compile(r"<(?:link|iframe|object|embed|base|img|source|track|frame)\b", re.I),
     "an element that loads or points elsewhere"),
]


def check_offline(path):
    text = open(path, encoding="utf-8").read()
    # The data: URLs' payloads are base64, which cannot hold these patterns' punctuation; the
    # scan covers them anyway.
    for pattern, what in URL_PATTERNS:
        m = pattern.search(text)
        if m:
            line = text.count("\n", 0, m.start()) + 1
            fail("{}:{}: {}: {!r}".format(path, line, what, text[max(0, m.start() - 40):m.end() + 40]))
    if "data:audio/wav;base64," not in text:
        fail(path + " carries no embedded audio")


def case_offline(args, work):
    wav, timing, _ = speech(args, work)
    stream = synth(args, work, timing, [], "vp.fap")
    page = preview(args, stream, os.path.join(work, "vp.html"),
                   ["--wav", wav, "--pw", os.path.join(args.examples, "victoria-peak.pw"),
                    "--timing", timing, "--title", "Victoria Peak"])
    check_offline(page)
    # A scan that finds nothing must be able to: the same scan flags each kind of URL.
    for bad in ('<img src="x.png">', "https://example.org", "url(x.woff)", "fetch('/x')",
                '<a href="/">', "@import 'x.css';", "import('./m.js')", "<link rel=preload>",
                "<script src='//cdn.example.org/x.js'>", "new WebSocket(u)"):
        probe = os.path.join(work, "probe.html")
        with open(probe, "w", encoding="utf-8") as f:
            f.write(open(page, encoding="utf-8").read() + bad)
        r = subprocess.run([sys.executable, __file__, "--check-offline", probe],
                           capture_output=True, text=True)
        if r.returncode == 0:
            fail("the offline scan missed " + bad)
    print("offline: no URL but data: ones in " + page)


def case_errors(args, work):
    timing = os.path.join(args.examples, "victoria-peak.txt")
    stream = synth(args, work, timing, [], "vp.fap")
    not_wav = os.path.join(work, "speech.mp3")
    with open(not_wav, "wb") as f:
        f.write(b"ID3\x03\x00 not a wave")
    out = os.path.join(work, "never.html")
    r = subprocess.run([args.fapgen, "preview", stream, "--wav", not_wav, "-o", out],
                       capture_output=True, text=True)
    if r.returncode != 1:
        fail("a non-WAV --wav: exit {}, expected 1\n{}".format(r.returncode, r.stderr))
    expected = not_wav + ':1:1: error: expected a WAV file (RIFF), found "ID3\\x03"'
    if expected not in r.stderr:
        fail("a non-WAV --wav: expected {!r} in\n{}".format(expected, r.stderr))
    if os.path.exists(out):
        fail("a page was written despite the error")
    r = subprocess.run([args.fapgen, "preview", stream], capture_output=True, text=True)
    if r.returncode != 2 or "expected -o OUT.html" not in r.stderr:
        fail("no -o: exit {}, {}".format(r.returncode, r.stderr))
    # Same input, same bytes.
    a = preview(args, stream, os.path.join(work, "a.html"), [])
    b = preview(args, stream, os.path.join(work, "b.html"), [])
    if open(a, "rb").read() != open(b, "rb").read():
        fail("two pages of one stream differ")
    print("errors: located, exit 1, no page written; same bytes twice")


def open_page(args, work, page):
    browser = Browser(args.chromium, work)
    browser.open("file://" + os.path.abspath(page))
    return browser


def check_drawn(browser, k, fap, label, tol_deg=0.002, tol_units=0.1, quiet=False):
    d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
    if d["frame"] != k:
        fail("{}: seek({}) drew frame {}".format(label, k, d["frame"]))
    value = lambda f: fap["values"].get(f, {}).get(k, 0.0)
    for key, f in (("headPitchDeg", 48), ("headYawDeg", 49), ("headRollDeg", 50)):
        if abs(d[key] - value(f) * AU_DEG) > tol_deg:
            fail("{} (frame {}): {} drawn {}, FAP {} is {} AU = {} deg".format(
                label, k, key, d[key], f, value(f), value(f) * AU_DEG))
    if abs(d["jawOpening"] - value(3)) > tol_units:
        fail("{} (frame {}): jaw drawn {}, FAP 3 is {}".format(label, k, d["jawOpening"], value(3)))
    # The lips as the standard places them: the inner lips' middles apart by -(FAP 4 + FAP 5).
    gap = max(0.0, -(value(4) + value(5)))
    if abs(d["lipGap"] - gap) > tol_units:
        fail("{} (frame {}): lip gap drawn {}, FAPs 4 + 5 give {}".format(label, k, d["lipGap"], gap))
    if not quiet:
        print("  {:<22} frame {:4}: pitch {:8.4f} deg (FAP 48 {:6.0f})  jaw {:7.2f} (FAP 3 {:4.0f})  "
              "lip gap {:7.2f}".format(label, k, d["headPitchDeg"], value(48), d["jawOpening"],
                                       value(3), d["lipGap"]))
    return d


def case_fap(args, work):
    wav, timing, phones = speech(args, work)
    stream = synth(args, work, timing, [], "vp.fap")
    fap = read_fap(stream)
    fps, frames = fap["fps"], fap["frames"]
    page = preview(args, stream, os.path.join(work, "vp.html"),
                   ["--wav", wav, "--pw", os.path.join(args.examples, "victoria-peak.pw"),
                    "--timing", timing, "--title", "太平山頂是香港最受歡迎名勝景點 (Victoria Peak)"])
    # The plot `fapgen plot` draws, inlined: its time axis and panels, read from the page's text.
    text = open(page, encoding="utf-8").read()
    root = re.search(r'<svg[^>]*data-time-start="([^"]+)"[^>]*data-time-end="([^"]+)"'
                     r'[^>]*data-plot-left="([^"]+)"[^>]*data-plot-right="([^"]+)"', text)
    if not root:
        fail("the page has no plot with fapgen plot's time axis")
    t0, t1, left, right = (float(v) for v in root.groups())
    panels = [(float(a), float(b)) for a, b in re.findall(
        r'<g class="panel"[^>]*data-top="([^"]+)"[^>]*data-bottom="([^"]+)"', text)]
    if len(panels) < 3:
        fail("the plot under the face has {} panels, expected head pitch, jaw, closure and "
             "visemes".format(len(panels)))

    pitch = fap["values"][48]
    jaw = fap["values"][3]
    closure = lambda k: (fap["values"][4].get(k, 0) + fap["values"][5].get(k, 0)
                         - jaw.get(k, 0))
    chosen = {"head-pitch peak": max(pitch, key=lambda k: (pitch[k], -k)),
              "head-pitch trough": min(pitch, key=lambda k: (pitch[k], k))}
    bilabial = [k for a, b, p in phones if p in ("p", "b", "m")
                for k in frames_in(a, b, fps, frames, lead=1)]
    if not bilabial:
        fail("the timing has no p, b or m")
    chosen["bilabial closure"] = max(bilabial, key=lambda k: (closure(k), -k))
    if closure(chosen["bilabial closure"]) < 0:
        fail("no frame of a p, b or m closes the lips in the stream")
    vowels = [k for a, b, p in phones if p.startswith("a")
              for k in frames_in(a, b, fps, frames, lead=1)]
    chosen["open vowel"] = max(vowels, key=lambda k: (jaw.get(k, 0), -k))
    # espeak-ng's speech runs without pauses: the long pause comes from a second page, of the
    # example's own timing (its pauses of 0.3-0.4 s).
    paused_timing = os.path.join(args.examples, "victoria-peak.txt")
    paused_stream = synth(args, work, paused_timing, [], "vp-paused.fap")
    paused_fap = read_fap(paused_stream)
    syllables = read_audacity(paused_timing)
    longest = max((b - a, a, b) for a, b, text in syllables
                  if text == "sil" and 0 < a and b < syllables[-1][1])
    paused_frame = int(round((longest[1] + longest[2]) / 2 * paused_fap["fps"]))
    paused_page = preview(args, paused_stream, os.path.join(work, "vp-paused.html"),
                          ["--pw", os.path.join(args.examples, "victoria-peak.pw"),
                           "--timing", paused_timing])

    browser = open_page(args, work, page)
    try:
        if browser.evaluate("fapgen.frameCount()") != frames or browser.evaluate("fapgen.fps()") != fps:
            fail("frameCount/fps differ from the stream's")
        print("frames checked against {} ({} frames at {} fps):".format(stream, frames, fps))
        drawn = {label: check_drawn(browser, k, fap, label) for label, k in chosen.items()}
        if not drawn["bilabial closure"]["lipsClosed"]:
            fail("the bilabial frame is drawn with open lips")
        if drawn["open vowel"]["lipGap"] < 100:
            fail("the open vowel is drawn with the lips {} apart".format(drawn["open vowel"]["lipGap"]))
        if drawn["head-pitch peak"]["headPitchDeg"] <= drawn["head-pitch trough"]["headPitchDeg"]:
            fail("the peak is not drawn lower than the trough")
        every = range(0, frames, 3)
        for k in every:
            check_drawn(browser, k, fap, "every third frame", quiet=True)
        print("  and every third frame ({} frames): the same".format(len(every)))

        # Stepping with the arrow keys.
        browser.evaluate("fapgen.seek(10)")
        for key, expect in (("ArrowRight", 11), ("ArrowRight", 12), ("ArrowLeft", 11)):
            code = 39 if key == "ArrowRight" else 37
            for kind in ("rawKeyDown", "keyUp"):
                browser.send("Input.dispatchKeyEvent", {"type": kind, "key": key, "code": key,
                                                        "windowsVirtualKeyCode": code})
            if browser.evaluate("fapgen.frame()") != expect:
                fail("{} did not step to frame {}".format(key, expect))

        # The audio clock: the paused audio moved by a script moves the face with it.
        if not browser.evaluate("!!fapgen.audio() && fapgen.audio().duration > 0"):
            fail("the page has no playable audio")
        duration = browser.evaluate("fapgen.audio().duration")
        for t in (0.0, 1.0, 2.52, 3.0 + 0.5 / fps, (frames - 1) / fps, duration + 5):
            got = browser.evaluate("fapgen.pause(); fapgen.audio().currentTime = {}; "
                                   "fapgen.sync()".format(t))
            now = browser.evaluate("fapgen.audio().currentTime")
            want = min(frames - 1, int(math.floor(now * fps + 1e-3)))
            if got != want:
                fail("audio at {} s (reads {}): frame {}, expected {}".format(t, now, got, want))
        # ... and its 'seeked' event does so without sync().
        k = browser.evaluate("""new Promise(resolve => {
            const a = fapgen.audio();
            a.addEventListener('seeked', () => setTimeout(() => resolve(fapgen.frame()), 0),
                               {once: true});
            a.currentTime = 4.01; })""", True)
        if k != int(4.01 * fps):
            fail("after the audio seeked to 4.01 s the page shows frame {}".format(k))
        # Playing: where the browser's audio output runs, the frame is the audio's.
        browser.evaluate("fapgen.seek(0); fapgen.setSpeed(1); fapgen.play()")
        time.sleep(0.6)
        state = browser.evaluate("[fapgen.clock(), fapgen.audio().currentTime, fapgen.frame(),"
                                 " fapgen.audio().paused]")
        browser.evaluate("fapgen.pause()")
        clock, now, k, paused = state
        if k < 1:
            fail("0.6 s of playing left the page at frame {}".format(k))
        if clock == "audio" and not paused:
            if abs(k - now * fps) > 2:
                fail("playing: frame {} while the audio is at {} s".format(k, now))
            print("playing: the audio clock ran (audio at {:.3f} s, frame {})".format(now, k))
        else:
            print("playing: no audio output in this browser, the page ran on its own clock "
                  "(frame {})".format(k))
        # Half speed on the page's own clock: about half the frames.
        browser.evaluate("fapgen.seek(0); fapgen.setSpeed(0.5)")
        browser.evaluate("fapgen.play()")
        time.sleep(0.8)
        k = browser.evaluate("fapgen.frame()")
        browser.evaluate("fapgen.pause(); fapgen.setSpeed(1)")
        if not 0.15 * fps <= k <= 0.7 * fps:
            fail("0.8 s at half speed reached frame {}".format(k))

        browser.evaluate("fapgen.seek({})".format(chosen["head-pitch trough"]))
        shot = os.path.join(work, "preview-victoria-peak.png")
        browser.screenshot(shot)
        if args.screenshot:
            shutil.copyfile(shot, args.screenshot)
        print("screenshot: " + shot)
        # The plot's cursor: at frame k, x = left + (k / fps - start) / (end - start) * width,
        # one line per panel from its top to its bottom.
        for k in (0, frames // 3, chosen["head-pitch peak"], frames - 1):
            x = browser.evaluate("fapgen.seek({}); fapgen.drawn().plotCursorX".format(k))
            want = left + (k / fps - t0) / (t1 - t0) * (right - left)
            if x is None or abs(x - want) > 0.01:
                fail("plot cursor at frame {}: x {} , expected {}".format(k, x, want))
        lines = browser.evaluate(
            "Array.from(document.querySelectorAll('#plot .plot-cursor'), "
            "l => [l instanceof SVGLineElement, +l.getAttribute('y1'), +l.getAttribute('y2')])")
        if lines != [[True, a, b] for a, b in panels]:
            fail("plot cursor lines: {}, expected one per panel {}".format(lines, panels))

        # The long pause, on the page of the example's own timing.
        browser.navigate("file://" + os.path.abspath(paused_page))
        print("a long pause ({:.2f}-{:.2f} s) in {}:".format(longest[1], longest[2], paused_stream))
        d = check_drawn(browser, paused_frame, paused_fap, "long pause")
        if not d["lipsClosed"] or abs(d["jawOpening"]) > 0.1:
            fail("the long pause is drawn with an open mouth")

        errors = browser.errors()
        if errors:
            fail("the page logged errors:\n" + "\n".join(errors))
        outside = [u for u in browser.requests()
                   if not (u.startswith("file://") or u.startswith("data:"))]
        if outside:
            fail("the page requested {}".format(outside))
    finally:
        browser.close()


def viseme_shapes(args):
    """The lip layer's targets per viseme, from `fapgen model`: {viseme number: {param: v}}."""
    model = tomllib.loads(run([args.fapgen, "model"]).stdout)
    keys = ["sil", "pbm", "fv", "th", "td", "kg", "ch", "sz", "nl", "r", "aa", "e", "i", "o", "u"]
    return {i: model["lips"]["targets"][key] for i, key in enumerate(keys)}


def case_viseme(args, work):
    wav, timing, phones = speech(args, work)
    stream = synth(args, work, timing, ["--lips", "viseme"], "visemes.fap")
    fap = read_fap(stream)
    fps, frames = fap["fps"], fap["frames"]
    if not fap["visemes"]:
        fail("the --lips viseme stream carries no FAP 1")
    targets = viseme_shapes(args)

    def expected(k, param):
        s1, s2, blend = fap["visemes"][k]
        w = blend / 63
        return w * targets[s1][param] + (1 - w) * targets[s2][param]

    page = preview(args, stream, os.path.join(work, "visemes.html"), [])
    browser = open_page(args, work, page)
    try:
        closed = opened = 0
        for k in sorted(fap["visemes"]):
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            if d["mouthSource"] != "viseme":
                fail("frame {} is drawn from {}, not the visemes".format(k, d["mouthSource"]))
            if abs(d["jawOpening"] - expected(k, "open_jaw")) > 0.1:
                fail("frame {} ({}): jaw drawn {}, the viseme blend gives {}".format(
                    k, fap["visemes"][k], d["jawOpening"], expected(k, "open_jaw")))
            gap = max(0.0, -(expected(k, "lower_t_midlip") + expected(k, "raise_b_midlip")))
            if abs(d["lipGap"] - gap) > 0.1:
                fail("frame {}: lip gap drawn {}, the viseme blend gives {}".format(k, d["lipGap"], gap))
            if abs(d["headPitchDeg"] - fap["values"].get(48, {}).get(k, 0) * AU_DEG) > 0.002:
                fail("frame {}: head pitch drawn {}".format(k, d["headPitchDeg"]))
            s1, _, blend = fap["visemes"][k]
            closed += s1 == 1 and blend == 63 and d["lipsClosed"]
            opened += s1 == 10 and d["lipGap"] > 150
        if not closed or not opened:
            fail("the viseme mouth closed on {} pbm frames and opened on {} aa frames".format(
                closed, opened))
        errors = browser.errors()
        if errors:
            fail("the page logged errors:\n" + "\n".join(errors))
        browser.screenshot(os.path.join(work, "preview-visemes.png"))
        print("visemes: {} frames drawn as the blend of the lip layer's shapes; closed on {} pbm "
              "frames, open on {} aa frames".format(len(fap["visemes"]), closed, opened))
    finally:
        browser.close()

def fap_text(name, fps, frames):
    """A .fap stream of the given frames, each {fap: value}."""
    out = ["2.1 {} {} {}".format(name, fps, len(frames))]
    for k, values in enumerate(frames):
        out.append(" ".join("1" if f in values else "0" for f in range(1, 69)))
        out.append(" ".join([str(k)] + [str(values[f]) for f in sorted(values)]))
    return "\n".join(out) + "\n"


def case_face(args, work):
    """Yaw, roll, eyelids and brows, which the synthesised streams leave at rest."""
    frames = [
        {49: 10000, 50: -8000, 19: 512, 21: 0, 20: 1024, 22: 1024,
         31: 200, 33: 200, 35: 200, 32: -100, 34: -100, 36: -100},
        {48: 5000, 49: -5000, 50: 3000, 19: 0, 21: 256, 20: -100, 22: 0, 33: 400},
    ]
    stream = os.path.join(work, "face.fap")
    with open(stream, "w", encoding="utf-8") as f:
        f.write(fap_text("face.fap", 25, frames))
    page = preview(args, stream, os.path.join(work, "face.html"), [])
    # What a front view must show: angles in degrees; each lid pair's closure as a share of the
    # iris diameter the neutral eye opens by (the lids stop where they meet); each brow's middle
    # raised by its middle FAP (33, 34), whatever its inner and outer points do.
    want = [
        {"headPitchDeg": 0, "headYawDeg": 10000 * AU_DEG, "headRollDeg": -8000 * AU_DEG,
         "eyelidClosureLeft": 0.5, "eyelidClosureRight": 1.0,
         "browRaiseLeft": 200, "browRaiseRight": -100},
        {"headPitchDeg": 5000 * AU_DEG, "headYawDeg": -5000 * AU_DEG, "headRollDeg": 3000 * AU_DEG,
         "eyelidClosureLeft": 0.25, "eyelidClosureRight": -100 / 1024,
         "browRaiseLeft": 400, "browRaiseRight": 0},
    ]
    browser = open_page(args, work, page)
    try:
        for k, expect in enumerate(want):
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            for key, value in expect.items():
                tol = 0.002 if key.endswith("Deg") else 0.01 if "Closure" in key else 0.1
                if abs(d[key] - value) > tol:
                    fail("frame {}: {} drawn {}, expected {}".format(k, key, d[key], value))
        errors = browser.errors()
        if errors:
            fail("the page logged errors:\n" + "\n".join(errors))
        print("face: yaw, roll, eyelids and brows drawn as FAPs 49, 50, 19-22 and 31-36 ask")
    finally:
        browser.close()


def case_living(args, work):
    """The example with --living: every frame where the stream closes both eyes (FAP 19 + 21
    and 20 + 22 at 1024) is drawn with the lids meeting, every frame with the lids at rest
    open, and the brows raised where FAPs 33, 34 raise them."""
    stream = os.path.join(work, "living.fap")
    run([args.fapgen, "synth", "--pw", os.path.join(args.examples, "victoria-peak.pw"),
         "--timing", os.path.join(args.examples, "victoria-peak.txt"), "--living", "--seed", "5",
         "-q", "-o", stream])
    fap = read_fap(stream)
    v = fap["values"]
    at = lambda f, k: v.get(f, {}).get(k, 0)
    closed = [k for k in range(fap["frames"])
              if at(19, k) + at(21, k) >= 1024 and at(20, k) + at(22, k) >= 1024]
    still = [k for k in range(fap["frames"]) if all(at(f, k) == 0 for f in range(19, 23))]
    raised = [k for k in range(fap["frames"]) if at(33, k) > 100]
    if not closed or not raised:
        fail("the --living stream closes the eyes on {} frames and raises the brows past 100 "
             "ENS on {}".format(len(closed), len(raised)))
    page = preview(args, stream, os.path.join(work, "living.html"), [])
    browser = open_page(args, work, page)
    try:
        for k in closed:
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            if d["eyelidClosureLeft"] < 0.999 or d["eyelidClosureRight"] < 0.999:
                fail("frame {}: the stream closes the eyes, the lids are drawn {} and {} "
                     "closed".format(k, d["eyelidClosureLeft"], d["eyelidClosureRight"]))
        for k in still[::10]:
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            if abs(d["eyelidClosureLeft"]) > 0.001 or abs(d["eyelidClosureRight"]) > 0.001:
                fail("frame {}: lids at rest drawn {} closed".format(k, d["eyelidClosureLeft"]))
        for k in raised:
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            if abs(d["browRaiseLeft"] - at(33, k)) > 0.1 or abs(d["browRaiseRight"] - at(34, k)) > 0.1:
                fail("frame {}: brows drawn {} and {}, the stream raises them {} and {}".format(
                    k, d["browRaiseLeft"], d["browRaiseRight"], at(33, k), at(34, k)))
        errors = browser.errors()
        if errors:
            fail("the page logged errors:\n" + "\n".join(errors))
        print("living: {} frames drawn with the eyes closed, {} with the brows raised".format(
            len(closed), len(raised)))
    finally:
        browser.close()


# How the page shows FAP 2 (preview.js, EXPRESSION_SHAPES; docs/preview.md): at intensity 63,
# joy raises the corners (12) by 150, surprise the middle brows (33) by 350.
PAGE_JOY_CORNER = 150
PAGE_SURPRISE_BROW = 350


def case_expression(args, work):
    timing = os.path.join(args.examples, "victoria-peak.txt")
    stream = synth(args, work, timing, ["--gaze", "saccades", "--idle", "sway", "--expression",
                                        "fap"], "living.fap")
    fap = read_fap(stream)
    values = fap["values"]
    v = lambda f, k: values.get(f, {}).get(k, 0)
    for f in (23, 24, 25, 26, 49, 50, 12, 19, 33, 41):
        if f not in values:
            fail("the living stream does not animate FAP {}".format(f))
    frames = range(fap["frames"])
    chosen = {
        "gaze away": max(frames, key=lambda k: abs(v(23, k))),
        "gaze pitch": max(frames, key=lambda k: abs(v(25, k))),
        "head yaw": max(frames, key=lambda k: abs(v(49, k))),
        "head roll": max(frames, key=lambda k: abs(v(50, k))),
        "smile": max(frames, key=lambda k: v(12, k)),
        "cheeks": max(frames, key=lambda k: v(41, k)),
        "eyes widened": min(frames, key=lambda k: v(19, k)),
        "brows": max(frames, key=lambda k: v(33, k)),
    }
    page = preview(args, stream, os.path.join(work, "living.html"), [])
    browser = open_page(args, work, page)
    try:
        for label, k in chosen.items():
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            closure = lambda top, bottom: (max(-3, v(top, k) * 20 / 1024) +
                                           max(-3, v(bottom, k) * 20 / 1024)) / 20
            want = {
                "gazeYawLeftDeg": v(23, k) * AU_DEG, "gazeYawRightDeg": v(24, k) * AU_DEG,
                "gazePitchLeftDeg": v(25, k) * AU_DEG, "gazePitchRightDeg": v(26, k) * AU_DEG,
                "headYawDeg": v(49, k) * AU_DEG, "headRollDeg": v(50, k) * AU_DEG,
                "headPitchDeg": v(48, k) * AU_DEG,
                "cornerLiftLeft": v(12, k), "cornerLiftRight": v(13, k),
                "cheekLiftLeft": v(41, k), "cheekLiftRight": v(42, k),
                "eyelidClosureLeft": closure(19, 21), "eyelidClosureRight": closure(20, 22),
                "browRaiseLeft": v(33, k), "browRaiseRight": v(34, k),
            }
            for key, value in want.items():
                tol = 0.002 if key.endswith("Deg") else 0.01 if "Closure" in key else 0.1
                if abs(d[key] - value) > tol:
                    fail("{} (frame {}): {} drawn {}, the stream gives {}".format(
                        label, k, key, d[key], value))
        if abs(v(23, chosen["gaze away"])) < 2 * 1745:
            fail("no saccade of 2 degrees or more in the stream")
        if v(12, chosen["smile"]) < 100 or v(19, chosen["eyes widened"]) > -50:
            fail("no smile or no widening in the stream")

        # The example with its third PW made (0.5, 1): surprise, beside the example's joy.
        pw = os.path.join(work, "surprise.pw")
        with open(os.path.join(args.examples, "victoria-peak.pw"), encoding="utf-8") as f:
            lines = f.read().splitlines()
        words = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith("#")]
        third = lines[words[2]].split()
        third[1:3] = ["0.5", "1"]
        lines[words[2]] = " ".join(third)
        with open(pw, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        stream = os.path.join(work, "select.fap")
        run([args.fapgen, "synth", "--pw", pw, "--timing", timing, "--expression", "select",
             "-o", stream])
        fap = read_fap(stream)
        values = fap["values"]
        shown = fap["expressions"]
        if len(shown) != fap["frames"]:
            fail("the --expression select stream carries FAP 2 in {} of {} frames".format(
                len(shown), fap["frames"]))
        page = preview(args, stream, os.path.join(work, "select.html"), [])
        browser.navigate("file://" + os.path.abspath(page))
        names = ["neutral", "joy", "sadness", "anger", "fear", "disgust", "surprise"]
        checked = set()
        for k, (s1, i1, s2, i2) in sorted(shown.items()):
            if i1 == 0 or i2 != 0 or s1 not in (1, 6) or s1 in checked:
                continue
            d = browser.evaluate("fapgen.seek({}); fapgen.drawn()".format(k))
            if d["expression"] != "FAP 2: {} {}".format(names[s1], i1):
                fail("frame {}: FAP 2 ({}, {}) shown as '{}'".format(k, s1, i1, d["expression"]))
            if s1 == 1:
                want = v(12, k) + PAGE_JOY_CORNER * i1 / 63
                got = d["cornerLiftLeft"]
            else:
                want = v(33, k) + PAGE_SURPRISE_BROW * i1 / 63
                got = d["browRaiseLeft"]
            if abs(got - want) > 0.1:
                fail("frame {}: {} {} drawn {}, expected {}".format(k, names[s1], i1, got, want))
            checked.add(s1)
        if checked != {1, 6}:
            fail("the stream's FAP 2 shows no frame of joy or surprise alone: {}".format(checked))
        errors = browser.errors()
        if errors:
            fail("the page logged errors:\n" + "\n".join(errors))
        print("expression: gaze, head yaw and roll, smile, cheeks, lids and brows drawn as the "
              "stream's FAPs; FAP 2 shown and drawn")
    finally:
        browser.close()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fapgen")
    p.add_argument("--speak")
    p.add_argument("--chromium")
    p.add_argument("--examples")
    p.add_argument("--work")
    p.add_argument("--case", choices=["offline", "errors", "fap", "viseme", "face", "living",
                                      "expression"])
    p.add_argument("--screenshot")
    p.add_argument("--check-offline", metavar="PAGE", help="scan one page and exit")
    args = p.parse_args()
    if args.check_offline:
        check_offline(args.check_offline)
        return
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    {"offline": case_offline, "errors": case_errors, "fap": case_fap,
     "viseme": case_viseme, "face": case_face, "living": case_living,
     "expression": case_expression}[args.case](args, args.work)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Opens a dcquad HTML report in headless Chromium (DevTools protocol over --remote-debugging-pipe,
no third-party packages), waits for window.dcquadViewer.ready, and prints / checks what it sees.

  html_report_test.py REPORT.html [--json R.json] [--screenshots DIR] [--timeout S] [--bench]
  html_report_test.py --dcquad BIN --mesh MESH --workdir DIR   (remeshes MESH with --report and
      --html into DIR first, then checks that page; screenshots in DIR/screenshots; the ctest test)

Checks (exit 1 on failure): counts equal the JSON report's; every mode changes the rendered
pixels against the previous mode; no console error or uncaught exception. --bench only prints
the time to ready and the file size. Bounded: every wait has a deadline; Chromium is killed on exit.
"""
import argparse, base64, json, os, shutil, struct, subprocess, sys, tempfile, time, zlib

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--hide-scrollbars",
         "--window-size=1280,800", "--remote-debugging-pipe"]


class Browser:
    def __init__(self, chromium, deadline):
        self.profile = tempfile.mkdtemp(prefix="dcquad-chromium-")
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        os.set_inheritable(to_child_r, True)
        os.set_inheritable(from_child_w, True)

        def fds():  # the child reads commands on fd 3 and writes replies on fd 4
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)
        self.proc = subprocess.Popen([chromium, *FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
                                     preexec_fn=fds, close_fds=False,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.deadline, self.next_id, self.buffer, self.events = deadline, 0, b"", []

    def close(self):
        self.proc.kill()
        self.proc.wait(timeout=10)
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read_message(self):
        import select
        while b"\0" not in self.buffer:
            left = self.deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no reply from Chromium before the deadline")
            ready, _, _ = select.select([self.from_child], [], [], left)
            if ready:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium closed the DevTools pipe")
                self.buffer += chunk
        msg, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_child, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._read_message()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply["result"]
            self.events.append(reply)


def png_pixels(data):
    """RGB(A) bytes of an 8-bit non-interlaced PNG (what Chromium's screenshots are)."""
    pos, chunks, header = 8, [], None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + n
    w, h, depth, ctype = header[:4]
    assert depth == 8 and ctype in (2, 6), "unexpected PNG format"
    bpp = 4 if ctype == 6 else 3
    raw, stride = zlib.decompress(b"".join(chunks)), w * bpp
    out, prev = bytearray(), bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return w, h, bpp, bytes(out)


def changed_fraction(png_a, png_b):
    wa, ha, bpp, a = png_pixels(png_a)
    wb, hb, _, b = png_pixels(png_b)
    if (wa, ha) != (wb, hb):
        return 1.0
    diff = sum(1 for i in range(0, len(a), bpp * 7) if a[i:i + 3] != b[i:i + 3])  # every 7th pixel
    return diff / (len(a) // (bpp * 7))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("html", nargs="?")
    ap.add_argument("--dcquad")
    ap.add_argument("--mesh")
    ap.add_argument("--workdir")
    ap.add_argument("--json")
    ap.add_argument("--screenshots")
    ap.add_argument("--timeout", type=float, default=90)
    ap.add_argument("--bench", action="store_true")
    ap.add_argument("--chromium", default=os.environ.get("DCQUAD_CHROMIUM", "/usr/bin/chromium"))
    args = ap.parse_args()
    if not os.access(args.chromium, os.X_OK):
        print(f"SKIP: no Chromium at {args.chromium} (scripts/setup.sh installs Debian's chromium)")
        return 77
    if args.dcquad:
        os.makedirs(args.workdir, exist_ok=True)
        stem = os.path.join(args.workdir, os.path.splitext(os.path.basename(args.mesh))[0])
        args.html, args.json = stem + ".html", stem + ".json"
        args.screenshots = args.screenshots or os.path.join(args.workdir, "screenshots")
        subprocess.run([args.dcquad, "remesh", args.mesh, stem + "_quads.obj", "--quiet", "--threads", "2",
                        "--report", args.json, "--html", args.html], check=True, timeout=args.timeout,
                       stdout=subprocess.DEVNULL)
    browser = Browser(args.chromium, time.monotonic() + args.timeout)
    failures = []
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            browser.send(f"{domain}.enable", session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": 1280, "height": 800, "deviceScaleFactor": 1, "mobile": False}, session=session)
        url = "file://" + os.path.abspath(args.html)
        t0 = time.monotonic()
        browser.send("Page.navigate", {"url": url}, session=session)
        wait = """new Promise((resolve) => { const t = () => { const v = window.dcquadViewer;
          if (v && (v.ready || v.error)) resolve(v.error ? 'error: ' + v.error : 'ready'); else setTimeout(t, 10); }; t(); })"""
        state = None
        while state is None:
            try:
                state = browser.send("Runtime.evaluate", {"expression": wait, "awaitPromise": True,
                                                          "returnByValue": True}, session=session)["result"]["value"]
            except RuntimeError as e:  # the navigation replaced the context mid-evaluation: retry
                if "context" not in str(e).lower():
                    raise
        ready_s = time.monotonic() - t0
        size = os.path.getsize(args.html)
        print(f"time to ready: {ready_s:.2f} s; file size: {size / 1e6:.2f} MB ({size} bytes); state: {state}")
        if state != "ready":
            failures.append(state)

        def ev(expr):
            return browser.send("Runtime.evaluate", {"expression": expr, "returnByValue": True},
                                session=session)["result"].get("value")
        counts = ev("window.dcquadViewer.counts")
        print("counts:", json.dumps(counts))
        if args.json:
            with open(args.json) as f:
                report = json.load(f)
            want = {"submeshes": len(report["submeshes"]), "curves": len(report["curves"]),
                    "quads": report["quality"]["quads"], "singularities": report["quality"]["singularities"]}
            if counts != want:
                failures.append(f"counts {counts} differ from the JSON report's {want}")
        if not args.bench:
            modes = ev("window.dcquadViewer.modes")
            previous = None
            for mode in modes:
                if not ev(f"window.dcquadViewer.setMode({json.dumps(mode)})"):
                    failures.append(f"setMode({mode}) refused")
                png = base64.b64decode(browser.send("Page.captureScreenshot", {"format": "png"}, session=session)["data"])
                if args.screenshots:
                    os.makedirs(args.screenshots, exist_ok=True)
                    with open(os.path.join(args.screenshots, f"{mode}.png"), "wb") as f:
                        f.write(png)
                if previous is not None:
                    frac = changed_fraction(previous, png)
                    print(f"mode {mode}: {100 * frac:.1f}% of sampled pixels changed")
                    if frac < 0.002:
                        failures.append(f"mode {mode} did not change the rendered pixels")
                previous = png
            pick = ev("JSON.stringify(window.dcquadViewer.pick(0))")
            print("pick(0):", pick)
        browser.send("Runtime.evaluate", {"expression": "0"}, session=session)  # flush pending events
        for e in browser.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                failures.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:400])
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                failures.append("console error: " + json.dumps(p.get("args", []))[:400])
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                failures.append("log error: " + p["entry"].get("text", "")[:400])
    finally:
        browser.close()
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

"""A class on one server (`make loadtest`, issue 15): N interface sessions
in tmux, each walking through the ground-track lab at the same time (open
the lab, pick a variant, edit e, run, preview the map, export the figures
into its own directory, quit), plus N answer-key runs of the command line
(`trajlab key ID --out DIR`, ID in turn groundtrack, entry, ascent).

Measured, and printed as goal lines (the format of bench/bench_goal.h):
  - key to screen update: every keystroke is sent, then the pane is read
    (capture-pane) until the expected change is on it; the time from the
    send to that capture, 95th percentile over all keystrokes < 200 ms;
  - every file complete and correct: each export and each key directory
    has the files of a lone run made before the load, every PNG decodes
    (chunk CRCs, zlib stream, the size of IHDR), every CSV has the lone
    run's number of rows;
  - memory per session: the peak resident size (VmHWM of
    /proc/PID/status, so at least every VmRSS it had) of each trajlab
    process of the interface, read before it quits, < 20 MB;
  - the total wall time (bounded by loadtest.sh's hard timeout).

The panes are read through tmux control mode (one `tmux -C` client per
session, on the private server): a read costs no process start, and a
read is made whenever the pane has new output (%output) or every 50 ms.

Usage (loadtest.sh sets up the temporary directory and the server socket,
and removes both whatever happens):
  python3 loadtest.py TRAJLAB TMPDIR SOCKET [SESSIONS [KEYS]]
"""
import asyncio
import os
import re
import resource
import signal
import struct
import sys
import time
import zlib

LAT_GOAL_MS = 200.0
RSS_GOAL_KB = 20 * 1024
STEP_TIMEOUT = 60.0       # one step of a walk, s (a run under the load)
KEY_LABS = ["groundtrack", "entry", "ascent"]


def goal(name, measured, unit, rel, target):
    ratio = measured / target if target else float("nan")
    met = ratio == ratio and (ratio >= 1.0 if rel == ">=" else ratio < 1.0)
    print("goal: %-34s %10.4g %-3s goal %-2s %-8.4g %-3s ratio %6.3f  %s"
          % (name, measured, unit, rel, target, unit, ratio, "met" if met else "MISSED"))
    sys.stdout.flush()
    return not met


# ---- file checks ---------------------------------------------------------

def png_ok(path):
    """The PNG decodes: signature, chunk CRCs, IHDR, the zlib stream of the
    IDAT chunks inflates to the size IHDR gives, IEND last."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        return "cannot read: %s" % e
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return "no PNG signature"
    pos, idat, ihdr, end = 8, [], None, False
    while pos + 8 <= len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc = data[pos + 8 + n:pos + 12 + n]
        if len(body) != n or len(crc) != 4:
            return "truncated %s chunk" % kind
        if struct.unpack(">I", crc)[0] != zlib.crc32(kind + body):
            return "bad CRC in %s" % kind
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            end = True
            break
        pos += 12 + n
    if not ihdr or not idat or not end:
        return "missing IHDR, IDAT or IEND"
    w, h, depth, color = ihdr[0], ihdr[1], ihdr[2], ihdr[3]
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(color)
    if channels is None or ihdr[6] != 0:
        return "unexpected colour type %d or interlace" % color
    try:
        raw = zlib.decompress(b"".join(idat))
    except zlib.error as e:
        return "zlib: %s" % e
    want = h * (1 + (w * channels * depth + 7) // 8)
    if len(raw) != want:
        return "%d bytes of pixels, %d expected for %dx%d" % (len(raw), want, w, h)
    return None


def rows(path):
    with open(path, "rb") as f:
        return sum(1 for _ in f)


def check_dir(ref, got, problems):
    """Compares the directory got with the lone run's ref: the same files,
    PNGs that decode, CSVs with as many rows; appends what is wrong."""
    rf = sorted(os.listdir(ref))
    gf = sorted(os.listdir(got)) if os.path.isdir(got) else []
    if rf != gf:
        problems.append("%s: files %s, a lone run wrote %s"
                        % (got, sorted(set(gf) ^ set(rf))[:5], len(rf)))
        return 0
    n = 0
    for name in gf:
        p = os.path.join(got, name)
        if name.endswith(".png"):
            why = png_ok(p)
            if why:
                problems.append("%s: %s" % (p, why))
        elif name.endswith(".csv") and rows(p) != rows(os.path.join(ref, name)):
            problems.append("%s: %d rows, a lone run wrote %d"
                            % (p, rows(p), rows(os.path.join(ref, name))))
        elif os.path.getsize(p) == 0:
            problems.append("%s: empty" % p)
        n += 1
    return n


# ---- tmux control mode -----------------------------------------------------

class Control:
    """One `tmux -C` client attached to a session: commands in order, their
    output as a list of lines; `changed` is set when the pane writes."""

    def __init__(self, sock, session):
        self.sock, self.session = sock, session
        self.waiting = []
        self.block = None
        self.changed = asyncio.Event()

    async def start(self):
        self.proc = await asyncio.create_subprocess_exec(
            "tmux", "-L", self.sock, "-C", "attach-session", "-t", self.session,
            stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.DEVNULL)
        self.reader = asyncio.ensure_future(self.read())
        # (no refresh-client -C: tmux 3.3a crashes when it comes before the attach)

    async def read(self):
        while True:
            line = await self.proc.stdout.readline()
            if not line:
                break
            s = line.decode("utf-8", "replace").rstrip("\n")
            if self.block is not None:
                if s.startswith("%end ") or s.startswith("%error "):
                    # flags 1: the answer to a command of ours (0: the attach)
                    if self.mine and self.waiting:
                        fut = self.waiting.pop(0)
                        if not fut.done():
                            fut.set_result(self.block)
                    self.block = None
                else:
                    self.block.append(s)
            elif s.startswith("%begin "):
                self.block = []
                self.mine = s.split()[-1] == "1"
            elif s.startswith("%output "):
                self.changed.set()
        for fut in self.waiting:
            if not fut.done():
                fut.set_result([])

    async def cmd(self, text):
        fut = asyncio.get_running_loop().create_future()
        self.waiting.append(fut)
        self.proc.stdin.write(text.encode() + b"\n")
        await self.proc.stdin.drain()
        return await fut

    async def screen(self):
        return "\n".join(await self.cmd("capture-pane -p -t %s" % self.session))

    async def close(self):
        try:
            self.proc.stdin.close()
            await asyncio.wait_for(self.proc.wait(), 5)
        except Exception:
            self.proc.kill()


def quote(s):
    return "'" + s.replace("'", "'\\''") + "'"


class Session:
    def __init__(self, k, args, variant):
        self.k, self.args, self.variant = k, args, variant
        self.name = "s%02d" % k
        self.work = os.path.join(args.tmp, "work-" + self.name)
        self.lat = []           # ms per keystroke
        self.during = []        # for each: sent while answer keys ran
        self.kinds = []         # for each: the key
        self.hwm = self.rss = None
        self.restored = None
        self.error = None

    async def wait_for(self, pred, timeout=STEP_TIMEOUT):
        """Reads the pane (at each output, else every 50 ms) until pred(screen)."""
        end = time.monotonic() + timeout
        while True:
            scr = await self.ctl.screen()
            if pred(scr):
                return scr
            if time.monotonic() > end:
                raise RuntimeError("%s: timed out; the screen:\n%s" % (self.name, scr))
            self.ctl.changed.clear()
            try:
                await asyncio.wait_for(self.ctl.changed.wait(), 0.05)
            except asyncio.TimeoutError:
                pass

    async def key(self, keys, expect=None, literal=False, label=None):
        """Sends keys and measures the time until the expected change: the
        pattern expect on the screen, or any change of the screen."""
        before = await self.ctl.screen()
        self.ctl.changed.clear()
        t0 = time.monotonic()
        running = self.args.keys_running > 0
        await self.ctl.cmd("send-keys -t %s %s%s" % (self.name, "-l " if literal else "",
                                                    quote(keys) if literal else keys))
        if expect:
            rx = re.compile(expect, re.M)
            scr = await self.wait_for(lambda s: rx.search(s))
        else:
            scr = await self.wait_for(lambda s: s != before)
        self.lat.append(1e3 * (time.monotonic() - t0))
        self.during.append(running)
        self.kinds.append(label or (keys if not literal or not keys.isdigit() else "digit"))
        return scr

    async def settle(self, expect, timeout=STEP_TIMEOUT):
        rx = re.compile(expect, re.M)
        return await self.wait_for(lambda s: rx.search(s), timeout)

    async def setup(self):
        """The session, trajlab started in it (its control client: attach)."""
        a = self.args
        os.makedirs(self.work)
        home = os.path.join(a.tmp, "home-" + self.name)
        os.makedirs(home)
        cmd = ("cd %s && exec env -i PATH=/usr/bin:/bin HOME=%s XDG_STATE_HOME=%s/state "
               "TERM=tmux-256color LANG=C.UTF-8 LC_ALL=C.UTF-8 TRAJLAB_DATA=%s %s"
               % (quote(self.work), quote(home), quote(home), quote(a.data), quote(a.trajlab)))
        p = await asyncio.create_subprocess_exec(
            "tmux", "-L", a.sock, "-f", a.conf, "new-session", "-d", "-x", "80", "-y", "24",
            "-s", self.name, cmd)
        if await p.wait() != 0:
            raise RuntimeError("%s: tmux new-session failed" % self.name)

    async def attach(self):
        self.ctl = Control(self.args.sock, self.name)
        await self.ctl.start()
        await self.settle(r"Chapter 1\.")

    async def walk(self):
        v = str(self.variant)
        try:
            pid = (await self.ctl.cmd("display-message -p -t %s '#{pane_pid}'" % self.name))[0]
            for _ in range(80):  # Down to the lab's row
                scr = await self.ctl.screen()
                if re.search(r"^> .*\[groundtrack\]", scr, re.M):
                    break
                cur = re.search(r"^> .*$", scr, re.M)
                await self.key("Down", None)
                await self.wait_for(lambda s: re.search(r"^> .*$", s, re.M) and
                                    (not cur or re.search(r"^> .*$", s, re.M).group(0) != cur.group(0)))
            else:
                raise RuntimeError("%s: no ground-track lab in the menu" % self.name)
            await self.key("Enter", r"No\.", label="Enter(lab)")
            await self.key(v, r"^>  *%s  " % v, literal=True)
            await self.key("Enter", r"variant %s of 20" % v, label="Enter(form)")
            for _ in range(60):  # Tab to the field e
                scr = await self.ctl.screen()
                status = scr.split("\n")[-2] if scr.count("\n") >= 1 else ""
                if status.startswith("e: "):
                    break
                await self.key("Tab", None)
            else:
                raise RuntimeError("%s: Tab does not reach e" % self.name)
            for ch in "0.3":
                await self.key(ch, None, literal=True)
            await self.key("Enter", r"^\* e .* 0\.3 ", label="Enter(e)")
            await self.key("F5", None)
            await self.settle(r"perigee radius r_p")
            await self.key("f", r"> map  *Ground track", literal=True)
            await self.key("Enter", r"Ground track: latitude", label="Enter(preview)")
            await self.key("e", r"Directory", literal=True)
            await self.key("Enter", None, label="Enter(export)")
            await self.settle(r"\d+ files written")
            with open("/proc/%s/status" % pid) as f:
                st = f.read()
            self.hwm = int(re.search(r"^VmHWM:\s*(\d+)", st, re.M).group(1))
            self.rss = int(re.search(r"^VmRSS:\s*(\d+)", st, re.M).group(1))
            await self.ctl.cmd("send-keys -t %s F10" % self.name)
            end = time.monotonic() + 20
            while True:  # the program exits with status 0
                d = await self.ctl.cmd("display-message -p -t %s '#{pane_dead} #{pane_dead_status}'"
                                       % self.name)
                if d and d[0].split()[:2] == ["1", "0"]:
                    break
                if d and d[0].startswith("1 ") and d[0].split()[1:2] not in ([], ["0"]):
                    raise RuntimeError("%s: exit status %s after F10" % (self.name, d[0]))
                if d and d[0].strip() == "1":
                    # dead without a status: tmux missed the SIGCHLD (its
                    # libutempter handler, tmux issue 311; tests/test_ui_lib.sh)
                    spid = await self.ctl.cmd("display-message -p '#{pid}'")
                    if spid and spid[0].isdigit():
                        os.kill(int(spid[0]), signal.SIGCHLD)
                if time.monotonic() > end:
                    raise RuntimeError("%s: still running 20 s after F10 (%s)" % (self.name, d))
                await asyncio.sleep(0.05)
            # (not judged: under load tmux may keep the last screen of a
            # pane that remains on exit, its final output unread)
            self.restored = "F1 Help" not in await self.ctl.screen()
        except Exception as e:  # noqa: BLE001 (reported, counted as a failure)
            self.error = str(e)
        await self.ctl.close()


async def key_run(args, k, lab):
    args.keys_running += 1
    out = os.path.join(args.tmp, "key-%02d" % k)
    t0 = time.monotonic()
    nice = ["nice", "-n", str(args.key_nice)] if args.key_nice else []
    p = await asyncio.create_subprocess_exec(
        *nice, args.trajlab, "key", lab, "--out", out, stdout=asyncio.subprocess.DEVNULL,
        stderr=asyncio.subprocess.PIPE)
    _, err = await p.communicate()
    args.keys_running -= 1
    return k, lab, out, p.returncode, time.monotonic() - t0, err.decode("utf-8", "replace")


async def lone_refs(args):
    """The lone runs, before the load: a key per lab, a run per variant."""
    for lab in KEY_LABS:
        p = await asyncio.create_subprocess_exec(
            args.trajlab, "key", lab, "--out", os.path.join(args.tmp, "ref-key-" + lab),
            stdout=asyncio.subprocess.DEVNULL)
        if await p.wait() != 0:
            raise RuntimeError("a lone `trajlab key %s` failed" % lab)
    for v in range(1, 10):
        d = os.path.join(args.tmp, "ref-run-%d" % v, "trajlab-out")
        p = await asyncio.create_subprocess_exec(
            args.trajlab, "run", "groundtrack", "--variant", str(v), "--set", "e=0.3",
            "--out", d, stdout=asyncio.subprocess.DEVNULL)
        if await p.wait() != 0:
            raise RuntimeError("a lone `trajlab run groundtrack -v %d` failed" % v)


def percentile(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    i = min(len(xs) - 1, max(0, int(round(q / 100.0 * len(xs) + 0.5)) - 1))
    return xs[i]


async def main(args):
    args.keys_running = 0
    await lone_refs(args)
    # a lone walk first: the latency of an idle machine, for comparison
    solo = Session(99, args, 7)
    solo.name = "solo"
    solo.work = os.path.join(args.tmp, "work-solo")
    await solo.setup()
    await solo.attach()
    await solo.walk()
    if solo.error:
        print("loadtest: the lone walk failed: " + solo.error)
    print("loadtest: a lone walk (no other session, no answer key): %d keystrokes, median %.0f ms, "
          "95th percentile %.0f ms, worst %.0f ms"
          % (len(solo.lat), percentile(solo.lat, 50), percentile(solo.lat, 95), max(solo.lat or [0])))
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    sessions = [Session(k, args, k % 9 + 1) for k in range(args.n)]
    # all on the main menu first: starting a process blocks the driver
    # every session first, one at a time, then the control clients: tmux
    # 3.3a's server crashes (a NULL dereference) when a session is made
    # while control clients are attached
    for s in sessions:
        await s.setup()
    await asyncio.gather(*[s.attach() for s in sessions])
    t_setup = time.monotonic() - t0
    t1 = time.monotonic()
    tasks = [asyncio.ensure_future(s.walk()) for s in sessions]
    keys = [asyncio.ensure_future(key_run(args, k, KEY_LABS[k % len(KEY_LABS)]))
            for k in range(args.keys)]
    await asyncio.gather(*tasks)
    t_ui = time.monotonic() - t1
    results = await asyncio.gather(*keys)
    total = time.monotonic() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_keys = cpu1.ru_utime + cpu1.ru_stime - cpu0.ru_utime - cpu0.ru_stime

    problems, nfiles = [], 0
    for s in sessions:
        if s.error:
            problems.append("session %s: %s" % (s.name, s.error))
            continue
        nfiles += check_dir(os.path.join(args.tmp, "ref-run-%d" % s.variant, "trajlab-out"),
                            os.path.join(s.work, "trajlab-out"), problems)
    tkey = []
    for k, lab, out, rc, dt, err in results:
        tkey.append(dt)
        if rc != 0:
            problems.append("key %d (%s): exit %d: %s" % (k, lab, rc, err.strip()[:200]))
        nfiles += check_dir(os.path.join(args.tmp, "ref-key-" + lab), out, problems)
    lat = [x for s in sessions for x in s.lat]
    lat_k = [x for s in sessions for x, d in zip(s.lat, s.during) if d]
    lat_q = [x for s in sessions for x, d in zip(s.lat, s.during) if not d]
    hwm = [s.hwm for s in sessions if s.hwm]
    rss = [s.rss for s in sessions if s.rss]
    for p in problems[:20]:
        print("loadtest: " + p)
    print("loadtest: %d sessions (%d walks done) and %d answer keys (%s%s) at once on %d CPUs"
          % (args.n, sum(1 for s in sessions if not s.error), args.keys, ", ".join(KEY_LABS),
             "; under nice -n %d" % args.key_nice if args.key_nice else "", os.cpu_count()))
    print("loadtest: %d keystrokes: key to screen update median %.0f ms, 95th percentile %.0f ms, "
          "worst %.0f ms" % (len(lat), percentile(lat, 50), percentile(lat, 95), max(lat or [0])))
    if lat_q:  # the walks outlasted the answer keys
        print("loadtest:   while the answer keys ran: %d keystrokes, median %.0f ms, 95th "
              "percentile %.0f ms; after them: %d, median %.0f ms, 95th percentile %.0f ms"
              % (len(lat_k), percentile(lat_k, 50), percentile(lat_k, 95), len(lat_q),
                 percentile(lat_q, 50), percentile(lat_q, 95)))
    by = {}
    for s in sessions:
        for x, k in zip(s.lat, s.kinds):
            by.setdefault(k, []).append(x)
    print("loadtest:   95th percentile by key: " + ", ".join(
        "%s %.0f ms (%d)" % (k, percentile(v, 95), len(v))
        for k, v in sorted(by.items(), key=lambda kv: -percentile(kv[1], 95))))
    print("loadtest: the driver (this script, tmux control clients not included) used %.1f s of "
          "CPU; load average %s" % (time.process_time(), open("/proc/loadavg").read().split()[:3]))
    if hwm:
        print("loadtest: trajlab interface processes: peak resident (VmHWM) %d to %d kB, "
              "resident before quitting (VmRSS) %d to %d kB"
              % (min(hwm), max(hwm), min(rss), max(rss)))
    print("loadtest: %d sessions to the main menu in %.1f s; then the walks took %.1f s and the "
          "answer keys %.1f to %.1f s each; everything (but the lone runs before) %.1f s"
          % (args.n, t_setup, t_ui, min(tkey or [0]), max(tkey or [0]), total))
    print("loadtest: the %d answer keys used %.1f s of CPU in all; %d of %d panes still showed the "
          "program's last screen after it exited with status 0 (not judged)"
          % (args.keys, cpu_keys, sum(1 for s in sessions if s.restored is False), args.n))
    print("loadtest: %d files checked (PNGs decoded, CSV rows against a lone run), %d problems"
          % (nfiles, len(problems)))
    missed = goal("loadtest.key_to_screen_p95", percentile(lat, 95), "ms", "<", LAT_GOAL_MS)
    missed |= goal("loadtest.session_peak_rss",
                   max(hwm) / 1024.0 if len(hwm) == args.n else float("nan"), "MB", "<",
                   RSS_GOAL_KB / 1024.0)
    missed |= goal("loadtest.files_wrong", len(problems), "", "<", 1)
    missed |= goal("loadtest.total_time", total, "s", "<", 300)
    return 1 if missed else 0


class Args:
    pass


if __name__ == "__main__":
    a = Args()
    a.trajlab, a.tmp, a.sock = sys.argv[1], sys.argv[2], sys.argv[3]
    a.n = int(sys.argv[4]) if len(sys.argv) > 4 else 30
    a.keys = int(sys.argv[5]) if len(sys.argv) > 5 else 30
    a.data = os.environ["TRAJLAB_DATA"]
    # an experiment, not the judged test: the answer keys at a lower priority
    a.key_nice = int(os.environ.get("LOADTEST_KEY_NICE", "0"))
    a.conf = os.path.join(a.tmp, "tmux.conf")
    sys.exit(asyncio.run(main(a)))

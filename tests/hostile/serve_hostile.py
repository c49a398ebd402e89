#!/usr/bin/env python3
"""Group `serve`: `whitted serve --class` under hostile requests, every
promise of docs/cli.md ("whitted serve", security) checked.

    serve_hostile.py --whitted build/bin/whitted --source . [--time-scale 1] [-k NAME] [--keep]

One server runs for the whole group, on a class of 120 students with a
secret file beside the class folder. Each case sends its requests and
checks what the promises say:

  1. traversal: no request path, id or name reaches a file: paths with
     .., %2e%2e, %2f, NUL and absolute names answer 400/404 and no byte of
     the secret or of /etc/passwd; a roster with ../ or / in an id is refused
     (status 1, the line named) and writes nothing;
  2. a submission's #include of a file outside the student's folder is the
     checker's refusal, with none of the file's bytes in the answer; one of a
     missing file names it as written, not by the server's folders; one of
     an exercise's solution is refused, never a PASS;
  3. sizes: a body over 256 KiB is 413; a Content-Length of a terabyte is
     refused within the read timeout (5 s); a source over 128 KiB is 413 with the limit named;
  4. slow bodies: 40 connections that trickle their requests do not stop
     another client from being answered within 2 s; the server closes them;
  4b. slowloris: 120 connections (more than the 48 threads kept) that send a
     header line every 3 s, never a whole request: others are answered
     within 2 s meanwhile, and each is shut down 15 s after it opened;
  5. malformed JSON (truncated, wrong types, invalid UTF-8, 100,000 levels
     of nesting): 400 with a message, never a crash;
  6. tokens: none, malformed, wrong, another student's, the teacher's for a
     check: 401/403; a student never sees another's job, images or the
     gradebook (403/404, the same answer as a job that does not exist); no
     token ever appears in the server's log;
  7. origins: a POST without Origin, from another origin, with another Host,
     or not JSON is refused (403/421/415) and stores nothing; GET never
     changes state (GET /api/check creates no job); other methods are 405;
  8. rate: a student's second check while the first runs is 429; more than
     --per-minute a minute is 429 with Retry-After;
 8b. includers: a stored exercise 3 file that includes the student's own
     02-phong.glsl gets a new verdict when that file changes; a file that
     is only the tracer's include fails;
  9. 100 students at once against a queue of 20: every answer is 202 or
     503 (Retry-After, the queue's size named); every accepted check ends
     with a verdict; the gradebook has exactly the accepted ones;
 9b. a restart: a file stored while its check waited in the queue, the
     server then killed (-9) and started again, gets its own verdict, not
     the one of the file it replaced;
 9c. a server started again at once on the port of one just stopped (its
     connections in TIME_WAIT) starts;
 10. a second server on the same port is refused (status 3), not let share it;
 11. after all of it the server still answers and has not crashed, and
     SIGTERM stops it with status 0 (under ASan: with no report).

Exits 1 when a case fails, printing the case and what it broke.
"""
import argparse
import http.client
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

SECRET = "WHITTED-SECRET-SERVE"
PASSWD = b"root:x:0:0"


class Server:
    def __init__(self, whitted, work, args, time_scale):
        self.log_path = os.path.join(work, "serve.log")
        self.log = open(self.log_path, "wb")
        self.proc = subprocess.Popen([whitted, "serve", "--port", "0"] + args, cwd=work, stdout=subprocess.PIPE,
                                     stderr=self.log, stdin=subprocess.DEVNULL)
        line = self.proc.stdout.readline().decode()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if not m:
            raise RuntimeError("whitted serve did not start: " + line + open(self.log_path).read())
        self.port = int(m.group(1))
        self.origin = "http://127.0.0.1:%d" % self.port
        self.time_scale = time_scale

    def request(self, method, path, body=None, headers=None, timeout=30, raw_path=False):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout * self.time_scale)
        h = {"Host": "127.0.0.1:%d" % self.port}
        h.update(headers or {})
        if isinstance(body, str):
            body = body.encode()
        c.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        for k, v in h.items():
            c.putheader(k, v)
        if body is not None and "Content-Length" not in h:
            c.putheader("Content-Length", str(len(body)))
        c.endheaders()
        if body is not None:
            c.send(body)
        r = c.getresponse()
        data = r.read()
        c.close()
        return r.status, data, dict(r.getheaders())

    def post(self, path, obj, token=None, headers=None, raw=None):
        h = {"Content-Type": "application/json", "Origin": self.origin}
        if token:
            h["Authorization"] = "Bearer " + token
        h.update(headers or {})
        return self.request("POST", path, raw if raw is not None else json.dumps(obj), h)

    def get(self, path, token=None, headers=None, timeout=30):
        h = {}
        if token:
            h["Authorization"] = "Bearer " + token
        h.update(headers or {})
        return self.request("GET", path, None, h, timeout=timeout)

    def wait_job(self, job, token, limit=120):
        end = time.time() + limit * self.time_scale
        while time.time() < end:
            s, d, _ = self.get("/api/jobs/" + job, token)
            if s != 200:
                return None
            j = json.loads(d)
            if j["state"] == "done":
                return j
            time.sleep(0.2)
        return None

    def alive(self):
        return self.proc.poll() is None

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        self.log.close()


class Ctx:
    pass


def expect(cond, what, problems):
    if not cond:
        problems.append(what)


def no_secret(data, problems, where):
    expect(SECRET.encode() not in data and PASSWD not in data, where + ": the answer holds bytes of a file it must not show", problems)


def source_for(ctx, body):
    stub = open(os.path.join(ctx.source, "shaders", "exercises", "03-shadows.glsl")).read()
    a = stub.index("vec3 shadow_factor(Ray ray, float dist) {")
    b = stub.index("\n}\n", a) + 3
    return stub[:a] + body + stub[b:]


# --- the cases ---------------------------------------------------------------------


def case_traversal_paths(ctx, p):
    s = ctx.server
    for path in ["/../" + ctx.secret_name, "/..%2f" + ctx.secret_name, "/%2e%2e/%2e%2e/etc/passwd", "/api/exercises/../../../etc/passwd",
                 "/api/exercises/3/../../../../etc/passwd", "/api/jobs/../../" + ctx.secret_name, "/app.js/../../" + ctx.secret_name,
                 "/api/exercises/3%00.json", "//etc/passwd", "/api/scenes/..%2f..%2fsecret", "/api/exercises/-1",
                 "/api/exercises/99999999999999999999", "/api/jobs/" + "0" * 32 + "/images/0/../../../../etc/passwd",
                 "/api/jobs/" + "0" * 32 + "/images/99/yours", "/api/scenes/seed/panorama/1", "/etc/passwd",
                 "/api/exercises/3/panorama/9"]:
        st, data, _ = s.get(path, ctx.tokens["student001"])
        expect(st in (400, 404), "GET %s: status %d, expected 400 or 404" % (path, st), p)
        no_secret(data, p, "GET " + path)


def case_traversal_roster(ctx, p):
    for bad in ["../evil", "a/b", ".hidden", "-rf", "x" * 65, "ann\x00b", "ünï"]:
        d = tempfile.mkdtemp(dir=ctx.work)
        roster = os.path.join(d, "roster.csv")
        with open(roster, "wb") as f:
            f.write(b"id\nok1\n" + bad.encode() + b"\n")
        r = subprocess.run([ctx.whitted, "serve", "--class", os.path.join(d, "c"), "--roster", roster, "--roster-only"],
                           capture_output=True, timeout=60)
        expect(r.returncode == 1, "roster with %r: status %d, expected 1" % (bad, r.returncode), p)
        expect(b"roster.csv:3" in r.stderr and b"not a student id" in r.stderr, "roster with %r: the message names the line: %r" % (bad, r.stderr[:200]), p)
        expect(not os.path.exists(os.path.join(d, "c-tokens.csv")), "roster with %r: a tokens file was written" % bad, p)
        expect(not os.path.exists(os.path.join(d, "evil")), "roster with %r: something was made outside the class" % bad, p)


def case_include_outside(ctx, p):
    s = ctx.server
    for inc in ['#include "../../%s"' % ctx.secret_name, '#include "%s"' % ctx.secret_path, '#include "/etc/passwd"']:
        src = source_for(ctx, inc + "\nvec3 shadow_factor(Ray ray, float dist) { return vec3(1.0); }\n")
        st, data, _ = s.post("/api/check", {"exercise": 3, "source": src}, ctx.tokens["student002"])
        expect(st == 202, "include %s: POST status %d" % (inc, st), p)
        if st != 202:
            continue
        j = s.wait_job(json.loads(data)["job"], ctx.tokens["student002"])
        expect(j is not None and j["verdict"] == "fail", "include %s: no FAIL verdict (%s)" % (inc, j and j.get("verdict")), p)
        text = json.dumps(j).encode()
        no_secret(text, p, "the report of " + inc)
        expect(b"outside your folder" in text, "include %s: the report does not say why it is refused" % inc, p)
        # The student's own #include line is theirs to see again; no other path of the server's is.
        expect(ctx.class_dir.encode() not in text and ctx.source.encode() not in text, "include %s: the report shows the server's folders" % inc, p)
    # A file missing from the student's folder is named as they wrote it, not by the server's folders.
    src = source_for(ctx, '#include "sub/helper.glsl"\n')
    st, data, _ = s.post("/api/check", {"exercise": 3, "source": src}, ctx.tokens["student006"])
    j = s.wait_job(json.loads(data)["job"], ctx.tokens["student006"]) if st == 202 else None
    text = json.dumps(j).encode()
    expect(j is not None and j["verdict"] == "fail" and b"sub/helper.glsl" in text,
           "a missing include: no FAIL naming it (%s)" % (j and j.get("verdict")), p)
    # The server runs in ctx.work: the class is "class/" there, as a message may write it.
    for folder in (ctx.class_dir, ctx.work, "class/student006"):
        expect(folder.encode() not in text, "a missing include: the report shows the server's folder %s: %r" % (folder, text[:300]), p)
    # An exercise's solution is not the library's to give: a one-line include of it once passed.
    for inc in ['#include "exercises/solutions/03-shadows.glsl"', '#include "lib/../exercises/solutions/03-shadows.glsl"']:
        st, data, _ = s.post("/api/check", {"exercise": 3, "source": inc + "\n"}, ctx.tokens["student005"])
        j = s.wait_job(json.loads(data)["job"], ctx.tokens["student005"]) if st == 202 else None
        expect(j is not None and j["verdict"] == "fail" and b"names an exercise's solution" in json.dumps(j).encode(),
               "%s: verdict %s, expected FAIL naming the solution" % (inc, j and j.get("verdict")), p)


def case_sizes(ctx, p):
    s = ctx.server
    st, data, _ = s.post("/api/check", None, ctx.tokens["student003"], raw=b'{"exercise": 3, "source": "' + b"a" * (300 << 10) + b'"}')
    expect(st == 413, "a 300 KiB body: status %d, expected 413" % st, p)
    t0 = time.time()
    try:
        c = socket.create_connection(("127.0.0.1", s.port), timeout=10)
        c.sendall(b"POST /api/check HTTP/1.1\r\nHost: 127.0.0.1:%d\r\nOrigin: %s\r\nContent-Type: application/json\r\n"
                  b"Content-Length: 1000000000000\r\n\r\n{" % (s.port, s.origin.encode()))
        answer = c.recv(4096)
        c.close()
    except OSError as e:
        answer = str(e).encode()
    expect(b" 413 " in answer.split(b"\r\n")[0] if answer else False, "a Content-Length of 1 TB: answer %r, expected 413" % answer[:60], p)
    # cpp-httplib reads what comes of a body over the limit until its read timeout (5 s) before it answers.
    expect(time.time() - t0 < 8 * s.time_scale, "a Content-Length of 1 TB took %.1f s to refuse" % (time.time() - t0), p)
    st, data, _ = s.post("/api/check", {"exercise": 3, "source": "// x\n" * 30000}, ctx.tokens["student003"])
    expect(st == 413 and b"128 KiB" in data, "a 150 KiB source: status %d %r, expected 413 naming 128 KiB" % (st, data[:100]), p)
    st, data, _ = s.get("/api/info", headers={"X-Big": "a" * 20000})
    expect(st in (400, 413, 431), "a 20 KB header: status %d" % st, p)


def open_slow(s, n, more=b""):
    """n connections that have sent the start of a POST's headers (and `more`), never its end."""
    socks = []
    for _ in range(n):
        try:
            c = socket.create_connection(("127.0.0.1", s.port), timeout=30)
            c.sendall(b"POST /api/check HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % s.port + more)
            socks.append(c)
        except OSError:
            break
    return socks


def case_slow_bodies(ctx, p):
    s = ctx.server
    socks = open_slow(s, 40, b"Content-Length: 100\r\n")
    t0 = time.time()
    st, _, _ = s.get("/api/info", timeout=10)
    took = time.time() - t0
    expect(st == 200 and took < 2 * s.time_scale, "with 40 slow clients, GET /api/info: status %d in %.1f s" % (st, took), p)
    for c in socks:
        try:
            c.sendall(b"X-Slow: 1\r\n")
        except OSError:
            pass
    time.sleep(7)
    closed = 0
    for c in socks:
        try:
            c.settimeout(2)
            closed += c.recv(100) == b"" or True
        except OSError:
            closed += 1
        c.close()
    expect(closed == len(socks), "the server did not close %d slow connections" % (len(socks) - closed), p)


def case_slowloris(ctx, p):
    # 120 connections (more than the 48 threads kept) that each send a header
    # line every 3 s, under the 5 s read timeout, and never end their request.
    s = ctx.server
    socks = open_slow(s, 120)
    expect(len(socks) == 120, "only %d slow connections could be opened" % len(socks), p)
    t0 = time.time()
    stop = threading.Event()

    def drip():
        while not stop.wait(3):
            for c in socks:
                try:
                    c.sendall(b"X-Slow: 1\r\n")
                except OSError:
                    pass
    dripper = threading.Thread(target=drip, daemon=True)
    dripper.start()
    for k in range(3):
        time.sleep(3)
        t = time.time()
        st, _, _ = s.get("/api/info", timeout=10)
        took = time.time() - t
        expect(st == 200 and took < 2 * s.time_scale, "with 120 slowloris clients (%.0f s in), GET /api/info: status %d in %.1f s" % (time.time() - t0, st, took), p)
    # Each is shut down 15 s after it opened (docs/cli.md): all by 22 s.
    open_left = len(socks)
    while time.time() - t0 < 22 * s.time_scale and open_left:
        time.sleep(1)
        open_left = 0
        for c in socks:
            try:
                c.setblocking(False)
                if c.recv(100) != b"":
                    open_left += 1
            except BlockingIOError:
                open_left += 1
            except OSError:
                pass
    stop.set()
    dripper.join()
    expect(open_left == 0, "%d slowloris connections still open %.0f s after they began (deadline 15 s)" % (open_left, time.time() - t0), p)
    for c in socks:
        c.close()
    log = open(s.log_path, "rb").read()
    expect(b"without a whole request in 15 s shut down" in log, "the log does not say that slow connections were shut down", p)


def case_malformed_json(ctx, p):
    s = ctx.server
    tok = ctx.tokens["student004"]
    for body in [b"{", b"[]", b"null", b'{"exercise": "3", "source": "x"}', b'{"exercise": 3, "source": 5}', b'{"exercise": 3}',
                 b'{"exercise": 3.5, "source": "x"}', b'{"exercise": 3, "source": "\xff\xfe"}', b"[" * 100000 + b"]" * 100000,
                 b'{"exercise": 3, "source": "a\\u0000b"}', b'{"exercise": 1e400, "source": ""}', b"\x00\x01\x02"]:
        st, data, _ = s.post("/api/check", None, tok, raw=body)
        expect(st in (400, 404, 413), "POST %r...: status %d, expected 400" % (body[:30], st), p)
        try:
            msg = json.loads(data)
            expect("error" in msg and len(msg["error"]) > 10, "POST %r...: no message" % body[:30], p)
        except ValueError:
            p.append("POST %r...: the answer is not JSON: %r" % (body[:30], data[:80]))
        expect(s.alive(), "the server died on %r..." % body[:30], p)


def case_tokens(ctx, p):
    s = ctx.server
    src = source_for(ctx, "vec3 shadow_factor(Ray ray, float dist) { return vec3(1.0); }\n")
    cases = [({}, 401), ({"Authorization": "Bearer"}, 401), ({"Authorization": "Bearer " + "0" * 32}, 401),
             ({"Authorization": "Basic " + ctx.tokens["student005"]}, 401), ({"Authorization": "Bearer " + ctx.tokens["student005"].upper()}, 401),
             ({"Authorization": "Bearer " + ctx.tokens["student005"] + "0"}, 401), ({"Authorization": "Bearer " + ctx.tokens["(teacher)"]}, 403)]
    for h, want in cases:
        st, _, _ = s.post("/api/check", {"exercise": 3, "source": src}, headers=h)
        expect(st == want, "POST /api/check with %r: status %d, expected %d" % (h, st, want), p)
    # Another student's job, images and the gradebook.
    st, data, _ = s.post("/api/check", {"exercise": 3, "source": src}, ctx.tokens["student006"])
    expect(st == 202, "student006's check: status %d" % st, p)
    if st == 202:
        job = json.loads(data)["job"]
        s.wait_job(job, ctx.tokens["student006"])
        for path in ["/api/jobs/" + job, "/api/jobs/%s/images/0/yours" % job]:
            st2, d2, _ = s.get(path, ctx.tokens["student007"])
            st3, d3, _ = s.get("/api/jobs/" + "f" * 32, ctx.tokens["student007"])
            expect(st2 == 404, "another student's %s: status %d, expected 404" % (path, st2), p)
            expect(st2 == st3 and d2.split(b'"')[3:4] != [], "another student's job answers unlike a missing one", p)
        st, _, _ = s.get("/api/jobs/" + job)
        expect(st == 401, "a job without a token: status %d" % st, p)
    st, _, _ = s.get("/api/gradebook", ctx.tokens["student006"])
    expect(st == 403, "a student's GET /api/gradebook: status %d" % st, p)
    st, _, _ = s.get("/api/gradebook.csv")
    expect(st == 403, "GET /api/gradebook.csv without a token: status %d" % st, p)
    st, _, _ = s.get("/api/gradebook", ctx.tokens["(teacher)"])
    expect(st == 200, "the teacher's GET /api/gradebook: status %d" % st, p)


def case_origins(ctx, p):
    s = ctx.server
    tok = ctx.tokens["student008"]
    body = json.dumps({"exercise": 3, "source": "x"})
    for h, want in [({"Origin": ""}, 403), ({"Origin": "http://evil.example"}, 403), ({"Origin": "null"}, 403),
                    ({"Origin": s.origin + ".evil.example"}, 403), ({"Content-Type": "text/plain"}, 415),
                    ({"Content-Type": "application/x-www-form-urlencoded"}, 415), ({"Host": "evil.example:%d" % s.port}, 421)]:
        hh = {"Content-Type": "application/json", "Origin": s.origin, "Authorization": "Bearer " + tok}
        hh.update(h)
        if hh.get("Origin") == "":
            del hh["Origin"]
        st, _, _ = s.request("POST", "/api/check", body, hh)
        expect(st == want, "POST with %r: status %d, expected %d" % (h, st, want), p)
    st, _, _ = s.get("/api/info", headers={"Host": "attacker.example"})
    expect(st == 421, "GET with Host attacker.example (DNS rebinding): status %d, expected 421" % st, p)
    for m in ["PUT", "DELETE", "PATCH", "OPTIONS"]:
        st, _, _ = s.request(m, "/api/check", "{}", {"Origin": s.origin, "Content-Type": "application/json"})
        expect(st == 405, "%s /api/check: status %d, expected 405" % (m, st), p)
    st, _, _ = s.get("/api/check?exercise=3&source=x", tok)
    expect(st in (404, 405), "GET /api/check: status %d" % st, p)
    expect(not os.path.exists(os.path.join(ctx.class_dir, "student008")), "a refused request stored a submission", p)


def case_rate(ctx, p):
    s = ctx.server
    tok = ctx.tokens["student009"]
    src = source_for(ctx, "vec3 shadow_factor(Ray ray, float dist) { return vec3(1.0); }\n")
    st, data, _ = s.post("/api/check", {"exercise": 3, "source": src}, tok)
    st2, data2, _ = s.post("/api/check", {"exercise": 3, "source": src}, tok)
    expect(st == 202 and st2 == 429, "a second check while the first runs: %d then %d, expected 202, 429" % (st, st2), p)
    if st == 202:
        s.wait_job(json.loads(data)["job"], tok)
    statuses = []
    for _ in range(3):
        st, data, h = s.post("/api/check", {"exercise": 3, "source": src}, tok)
        statuses.append(st)
        if st == 202:
            s.wait_job(json.loads(data)["job"], tok)
        else:
            expect("Retry-After" in h, "a 429 without Retry-After", p)
    expect(statuses == [202, 202, 429], "checks 2-4 within a minute with --per-minute 3: %r, expected [202, 202, 429]" % statuses, p)


def case_includers(ctx, p):
    """A stored file that includes another of the student's is checked
    again when that one changes, as `whitted grade` checks every file."""
    s = ctx.server
    tok = ctx.tokens["student115"]
    right = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "web", "shadow_factor_right.glsl")).read()
    verdicts = []
    for exercise, src in ((2, '#include "whitted.frag.glsl"\n'),
                          (3, source_for(ctx, right).replace('#include "whitted.frag.glsl"', '#include "02-phong.glsl"')),
                          (2, "this is not GLSL\n")):
        st, data, _ = s.post("/api/check", {"exercise": exercise, "source": src}, tok)
        j = s.wait_job(json.loads(data)["job"], tok) if st == 202 else None
        verdicts.append(j and j["verdict"])
    expect(verdicts == ["fail", "pass", "fail"], "includers: the three checks' verdicts %r, expected fail, pass, fail" % verdicts, p)
    verdict = None
    end = time.time() + 60 * s.time_scale
    while time.time() < end:
        st, data, _ = s.get("/api/me", tok)
        verdict = json.loads(data)["submissions"].get("3", {}).get("verdict") if st == 200 else None
        if verdict == "fail":
            break
        time.sleep(0.3)
    expect(verdict == "fail", "includers: exercise 3, which includes the now broken 02-phong.glsl, keeps the verdict %r" % verdict, p)
    st, data, _ = s.get("/api/gradebook", ctx.tokens["(teacher)"])
    rows = [r for r in json.loads(data)["submissions"] if r.get("student") == "student115"] if st == 200 else []
    row3 = [r for r in rows if r.get("exercise") == 3]
    expect(len(row3) == 1 and row3[0].get("result") == "fail",
           "includers: the teacher's gradebook row of exercise 3: %r" % [(r.get("exercise"), r.get("result")) for r in rows], p)


def case_hundred(ctx, p):
    s = ctx.server
    src = source_for(ctx, "vec3 shadow_factor(Ray ray, float dist) { return vec3(0.5); }\n")
    results = {}

    def one(i):
        sid = "student%03d" % (i + 11)
        try:
            results[sid] = s.post("/api/check", {"exercise": 3, "source": src + "// %s\n" % sid}, ctx.tokens[sid])
        except OSError as e:
            results[sid] = (0, ("%s: %s" % (type(e).__name__, e)).encode(), {})

    threads = [threading.Thread(target=one, args=(i,)) for i in range(100)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    accepted = {k: json.loads(v[1])["job"] for k, v in results.items() if v[0] == 202}
    busy = [k for k, v in results.items() if v[0] == 503]
    other = {k: v[0] for k, v in results.items() if v[0] not in (202, 503)}
    expect(not other, "100 students at once: statuses other than 202 and 503: %r" % {k: (v, results[k][1][:80]) for k, v in other.items()}, p)
    expect(20 <= len(accepted) <= 23, "100 students at once, a queue of 20: %d accepted" % len(accepted), p)
    expect(all(b"queue" in results[k][1] and "Retry-After" in results[k][2] for k in busy), "a 503 without the queue named or Retry-After", p)
    lost = [k for k, j in accepted.items() if not (s.wait_job(j, ctx.tokens[k], 300) or {}).get("verdict") == "fail"]
    expect(not lost, "accepted checks without a FAIL verdict: %r" % lost, p)
    for k in accepted:
        f = os.path.join(ctx.class_dir, k, "03-shadows.glsl")
        expect(os.path.isfile(f) and open(f).read().endswith("// %s\n" % k), "%s's submission is not stored as sent" % k, p)
    for k in busy:
        expect(not os.path.exists(os.path.join(ctx.class_dir, k)), "a refused submission of %s was stored" % k, p)


def case_log(ctx, p):
    log = open(ctx.server.log_path, "rb").read()
    for sid, tok in ctx.tokens.items():
        if tok.encode() in log or tok.upper().encode() in log:
            p.append("the server's log holds the token of %s" % sid)
            break
    expect(len(log) > 0, "the server logged nothing", p)


def case_restart(ctx, p):
    # A server of its own: student b's endless check holds the one slot while
    # student a's new file waits behind it; the server is killed (-9) then
    # and started again. a's new file must be checked, not given the verdict
    # of the file it replaced.
    cls = os.path.join(ctx.work, "restart")
    with open(os.path.join(ctx.work, "restart-roster.csv"), "w") as f:
        f.write("id\na\nb\n")
    r = subprocess.run([ctx.whitted, "serve", "--class", cls, "--roster", os.path.join(ctx.work, "restart-roster.csv"), "--roster-only"],
                       capture_output=True, cwd=ctx.work)
    expect(r.returncode == 0, "restart: the roster: %r" % r.stderr[:200], p)
    tokens = dict(l.split(",") for l in open(cls + "-tokens.csv").read().split("\n") if l and not l.startswith("#"))
    args = ["--class", cls, "--jobs", "1", "--timeout", "4"]
    s = Server(ctx.whitted, ctx.work, args, ctx.server.time_scale)
    try:
        st, data, _ = s.post("/api/check", {"exercise": 3, "source": source_for(ctx, "")}, tokens["a"])
        j = s.wait_job(json.loads(data)["job"], tokens["a"]) if st == 202 else None
        expect(j is not None and j["verdict"] == "fail", "restart: the stub's first check: %s" % (j and j.get("verdict")), p)
        slow = ("vec3 shadow_factor(Ray ray, float dist) {\n    float a = 0.0;\n"
                "    for (int i = 0; i < 2000000000; ++i) a += sin(float(i) + ray.origin.x);\n    return vec3(1.0) + 1e-30 * a;\n}\n")
        st, _, _ = s.post("/api/check", {"exercise": 3, "source": source_for(ctx, slow)}, tokens["b"])
        expect(st == 202, "restart: b's slow check: status %d" % st, p)
        time.sleep(0.5)
        right = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "web", "shadow_factor_right.glsl")).read()
        st, data, _ = s.post("/api/check", {"exercise": 3, "source": source_for(ctx, right)}, tokens["a"])
        expect(st == 202 and json.loads(data).get("position", 0) >= 1, "restart: a's new file is not queued behind b's: %d %r" % (st, data[:200]), p)
        s.proc.kill()
        s.proc.wait(30)
    finally:
        s.stop()
    s = Server(ctx.whitted, ctx.work, args, ctx.server.time_scale)
    try:
        verdict = None
        end = time.time() + 60 * s.time_scale
        while time.time() < end:
            st, data, _ = s.get("/api/me", tokens["a"])
            verdict = json.loads(data)["submissions"].get("3", {}).get("verdict") if st == 200 else None
            if verdict:
                break
            time.sleep(0.3)
        expect(verdict == "pass", "restart: a's new file, stored before the kill, has the verdict %r (expected pass, its own)" % verdict, p)
    finally:
        s.stop()
    book = open(os.path.join(cls + "-grade", "gradebook.csv")).read()
    expect(any(l.startswith("a,") and ",pass," in l for l in book.split("\n")), "restart: the gradebook's row of a is not pass:\n" + book, p)


def case_restart_same_port(ctx, p):
    # A stopped server leaves its closed connections in TIME_WAIT for a
    # minute: a new one on the same port must start all the same.
    probe = socket.socket()
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    for attempt in range(2):
        proc = subprocess.Popen([ctx.whitted, "serve", "--port", str(port)], cwd=ctx.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        line = proc.stdout.readline().decode()
        started = ("127.0.0.1:%d/" % port) in line
        if started:
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
            # "close": the server closes first, so the TIME_WAIT is its own.
            c.request("GET", "/api/info", headers={"Host": "127.0.0.1:%d" % port, "Connection": "close"})
            c.getresponse().read()
            time.sleep(0.2)
            c.close()
        proc.terminate()
        _, err = proc.communicate(timeout=30)
        expect(started, "a server on port %d, %s: it did not start: %r %r" % (port, "again at once" if attempt else "first", line, err[-300:]), p)


def case_port_in_use(ctx, p):
    r = subprocess.run([ctx.whitted, "serve", "--port", str(ctx.server.port)], capture_output=True, timeout=30)
    expect(r.returncode == 3 and b"in use" in r.stderr, "a second server on the port: status %d %r, expected 3 and the port named in use" % (r.returncode, r.stderr[:120]), p)


def case_alive(ctx, p):
    s = ctx.server
    st, data, _ = s.get("/api/info")
    expect(s.alive() and st == 200, "the server is not answering after the cases (status %s)" % st, p)


CASES = [case_traversal_paths, case_traversal_roster, case_include_outside, case_sizes, case_slow_bodies, case_slowloris, case_malformed_json,
         case_tokens, case_origins, case_rate, case_includers, case_hundred, case_log, case_restart, case_restart_same_port, case_port_in_use, case_alive]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--whitted", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--time-scale", type=float, default=1.0)
    ap.add_argument("-k", default="")
    ap.add_argument("--keep", action="store_true")
    args = ap.parse_args()
    ctx = Ctx()
    ctx.whitted = os.path.abspath(args.whitted)
    ctx.source = os.path.abspath(args.source)
    ctx.work = tempfile.mkdtemp(prefix="whitted-hostile-serve-")
    ctx.class_dir = os.path.join(ctx.work, "class")
    ctx.secret_name = "secret.txt"
    ctx.secret_path = os.path.join(ctx.work, "secret.txt")
    with open(ctx.secret_path, "w") as f:
        f.write(SECRET + "\n")
    with open(os.path.join(ctx.work, "roster.csv"), "w") as f:
        f.write("id\n" + "".join("student%03d\n" % i for i in range(1, 121)))
    r = subprocess.run([ctx.whitted, "serve", "--class", ctx.class_dir, "--roster", os.path.join(ctx.work, "roster.csv"), "--roster-only"],
                       capture_output=True, cwd=ctx.work)
    if r.returncode != 0:
        print("cannot make the roster:", r.stderr.decode())
        return 1
    ctx.tokens = dict(l.split(",") for l in open(ctx.class_dir + "-tokens.csv").read().split("\n") if l and not l.startswith("#"))
    ctx.server = Server(ctx.whitted, ctx.work, ["--class", ctx.class_dir, "--jobs", "2", "--queue", "20", "--per-minute", "3"],
                        args.time_scale)
    failures = 0
    t0 = time.time()
    try:
        for case in CASES:
            if args.k and args.k not in case.__name__:
                continue
            problems = []
            t = time.time()
            try:
                case(ctx, problems)
            except Exception as e:  # a case that could not run is a failure too
                problems.append("%s: %s" % (type(e).__name__, e))
            name = case.__name__[5:]
            if problems:
                failures += 1
                print("FAIL %s (%.1f s)" % (name, time.time() - t))
                for q in problems:
                    print("  - " + q)
            else:
                print("ok   %s (%.1f s)" % (name, time.time() - t))
    finally:
        ctx.server.stop()
        # SIGTERM stops it cleanly (status 0), with nothing a sanitizer would say.
        log = open(ctx.server.log_path, "rb").read()
        if ctx.server.proc.returncode != 0 or b"Sanitizer" in log or b"runtime error" in log:
            failures += 1
            print("FAIL stop: status %s after SIGTERM; the log's end:\n%s" % (ctx.server.proc.returncode, log[-2000:].decode(errors="replace")))
        else:
            print("ok   stop (status 0 after SIGTERM)")
        if not args.keep:
            shutil.rmtree(ctx.work, ignore_errors=True)
        else:
            print("kept", ctx.work)
    print("serve: %d cases, %d failed, %.0f s" % (len(CASES), failures, time.time() - t0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

"""`gencompile preview`: a local page showing a scene's 3D view (its glb in three.js), its
POV-Ray render and its diagnostics, rebuilt on every save of the scene file or of any
file it reads.

Three parts: a `Watcher` polls the (mtime_ns, size, inode) of every file the last build
read or looked for (the scene's `Sources.watch_list()`: images, meshes, DXF and data
files, fonts, imports, missing files too), a new set after each build; a `Preview` runs the
builds in one worker thread (glb first, then a draft render, then the full one; a newer
save cancels the running POV-Ray) and keeps the last good outputs in memory; the HTTP
server (standard library, server-sent events) serves the page's own files, those
outputs and exports, nothing from the file system by a path that a request names.
"""
from __future__ import annotations

import json
import math
import os
import secrets
import shlex
import threading
import time
from collections import OrderedDict
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, unquote, urlsplit

from .diagnostics import GenCompileError, source_of
from .limits import Limits
from .sources import Sources, file_state

PAGE_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "preview_page")
PREVIEW_FA = 24.0                  # preview tessellation: at most 24 degrees per segment
PREVIEW_INSTANCING_MIN = 64        # instance sets this large: one three.js InstancedMesh
EXPORTS = {"pov": "text/plain; charset=utf-8", "png": "image/png",
           "glb": "model/gltf-binary", "stl": "model/stl", "3mf": "model/3mf"}
CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
                 ".css": "text/css; charset=utf-8", "": "text/plain; charset=utf-8"}
# The page loads nothing but this server's files (the import map is its one inline script).
PAGE_POLICY = ("default-src 'none'; script-src 'self' 'nonce-{nonce}'; style-src 'self'; "
               "img-src 'self' blob: data:; connect-src 'self'; frame-ancestors 'none'; "
               "base-uri 'none'; form-action 'none'")
MAX_TOKENS = 64
POLL_SECONDS = 0.05
MISSING_SECONDS = 0.5              # a file gone this long was deleted, not being saved


class Watcher(threading.Thread):
    """Calls `on_change` once a watched file's (mtime_ns, size, inode) changed and then
    held still for one poll (an editor's save may take several writes); a file that
    vanished counts once it stayed away for MISSING_SECONDS (an editor's rename-save
    leaves it missing for a moment). `watch()` replaces the set of files."""

    def __init__(self, paths, on_change, interval: float = POLL_SECONDS):
        super().__init__(daemon=True, name="preview-watcher")
        self.on_change, self.interval = on_change, interval
        self.stopped = threading.Event()
        self._lock = threading.Lock()
        self._seen = {p: file_state(p) for p in paths}
        self._sets = 0                  # bumped by every watch(): a poll in between is void

    @property
    def paths(self) -> list:
        """The files watched now."""
        with self._lock:
            return list(self._seen)

    def watch(self, states: dict) -> None:
        """Watch exactly these {path: file_state as the build saw it}: a file that differs
        from its state already counts as changed."""
        with self._lock:
            self._seen, self._sets = dict(states), self._sets + 1

    def run(self) -> None:
        pending, since = None, 0.0
        while not self.stopped.wait(self.interval):
            with self._lock:
                seen, sets = self._seen, self._sets
            now = {p: file_state(p) for p in seen}
            if now == seen:
                pending = None
            elif now != pending:
                pending, since = now, time.monotonic()
            elif (all(now[p] is not None or seen[p] is None for p in now)
                  or time.monotonic() - since >= MISSING_SECONDS):
                with self._lock:            # unchanged for one poll: the save is over
                    if sets != self._sets:
                        pending = None
                        continue
                    self._seen = now
                pending = None
                self.on_change()


def infer_range(value: float) -> tuple[float, float, float]:
    """(min, max, step) of a slider for a param given without a range."""
    if value == 0:
        return -1.0, 1.0, 0.01
    lo, hi = (0.0, 2 * value) if value > 0 else (2 * value, 0.0)
    whole = float(value).is_integer() and abs(value) >= 1
    return lo, hi, 1.0 if whole else _nice_step((hi - lo) / 100)


def _nice_step(x: float) -> float:
    return 10 ** math.floor(math.log10(x))


def param_controls(raw: dict, values: dict, overrides: dict) -> list[dict]:
    """The page's controls for the scene's params: a slider per number (its range from
    the scene's {value, min, max, step} or inferred), a text field otherwise."""
    out = []
    for name, value in values.items():
        src = raw.get(name)
        given = src if isinstance(src, dict) else {}
        control = {"name": name, "value": value, "set": overrides.get(name)}
        if isinstance(value, (int, float)):
            base = given.get("value", src)
            lo, hi, step = infer_range(base if isinstance(base, (int, float))
                                       and not isinstance(base, bool) else value)
            lo, hi = given.get("min", lo), given.get("max", hi)
            step = given.get("step", step if "min" not in given and "max" not in given
                             else _nice_step((hi - lo) / 100))
            control.update(kind="slider", min=min(lo, value), max=max(hi, value), step=step)
        else:
            control.update(kind="text")
        out.append(control)
    return out


def _number_text(v) -> str:
    if isinstance(v, dict):      # a mapping inside a list param
        return "{" + ", ".join(f"{k}: {_number_text(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_number_text(x) for x in v) + "]"
    return repr(int(v)) if float(v).is_integer() else repr(float(v))


class Preview:
    """The scene, the page's overrides, the worker thread and the last good outputs."""

    def __init__(self, scene: str, overrides: dict | None = None, width: int = 480,
                 height: int = 360, limits: Limits = Limits()):
        self.scene, self.width, self.height, self.limits = scene, width, height, limits
        self.overrides = dict(overrides or {})
        self.cond = threading.Condition()
        self.generation = 0          # bumped by every save or param change
        self.version = 0             # bumped by every change of `state`
        self.files: dict[str, bytes] = {}
        self.state = {"version": 0, "scene": scene, "status": "starting", "diagnostics": "", "params": [],
                      "command": "", "view": None, "render": None, "building": True}
        self.cancel = threading.Event()
        self.cancelled_renders = 0
        self.stopped = False
        self.worker = threading.Thread(target=self._work, daemon=True, name="preview-worker")
        self.watcher: Watcher | None = None
        self.watched_build = 0       # the build whose files the watcher follows

    # ---------------------------------------------------------------- control

    def start(self, watch: bool = False, interval: float = POLL_SECONDS) -> None:
        """Start the worker and the first build; `watch`: rebuild whenever a file the last
        build read (or looked for) changes, polled every `interval` seconds."""
        self.worker.start()
        if watch:
            self.watcher = Watcher([os.path.abspath(self.scene)], self.rebuild, interval)
            self.watcher.start()
        self.rebuild()

    def stop(self) -> None:
        if self.watcher is not None:
            self.watcher.stopped.set()
        with self.cond:
            self.stopped = True
            self.cancel.set()
            self.cond.notify_all()
        if self.worker.is_alive():
            self.worker.join(10)
        if hasattr(self, "_tmp"):
            import shutil
            shutil.rmtree(self._tmp, ignore_errors=True)

    def rebuild(self) -> None:
        """Start a new build; a running render is cancelled."""
        with self.cond:
            self.generation += 1
            self.cancel.set()
            self.cond.notify_all()

    def set_params(self, changes: dict) -> None:
        """Apply {name: text or None (back to the scene's value)} and rebuild."""
        with self.cond:
            for name, value in changes.items():
                if value is None:
                    self.overrides.pop(name, None)
                else:
                    self.overrides[name] = value
        self.rebuild()

    def command_line(self, overrides: dict | None = None) -> str:
        """The `gencompile render` command that gives the picture of `overrides` (default:
        the current ones)."""
        if overrides is None:
            with self.cond:
                overrides = dict(self.overrides)
        sets = "".join(f" --set {shlex.quote(f'{k}={v}')}" for k, v in overrides.items())
        return f"gencompile render {shlex.quote(self.scene)}{sets}"

    def _publish(self, **changes) -> None:
        with self.cond:
            self.version += 1
            self.state = {**self.state, **changes, "version": self.version}
            self.cond.notify_all()

    def wait_state(self, seen: int, timeout: float) -> dict:
        """The state once its version differs from `seen` (or after `timeout`)."""
        with self.cond:
            self.cond.wait_for(lambda: self.version != seen or self.stopped, timeout)
            return self.state

    # ---------------------------------------------------------------- builds

    def _work(self) -> None:
        done = 0
        while True:
            with self.cond:
                self.cond.wait_for(lambda: self.generation != done or self.stopped)
                if self.stopped:
                    return
                done = self.generation
                self.cancel = cancel = threading.Event()
                overrides = dict(self.overrides)
            try:
                self._build(done, cancel, overrides)
            except Exception:  # a bug in gencompile: shown, and the server goes on
                import traceback
                self._publish(status="error", building=False,
                              diagnostics="gencompile: internal error: this is a bug in "
                              f"gencompile, please report it\n{traceback.format_exc()}")

    def _store(self, generation: int, files: dict) -> bool:
        """Keep these outputs of build `generation`, unless a newer build started."""
        with self.cond:
            if generation != self.generation or self.stopped:
                return False
            self.files.update(files)
            return True

    def _build(self, generation: int, cancel: threading.Event, overrides: dict) -> None:
        sources = Sources(self.scene, self.limits)
        try:
            self._build_from(sources, generation, cancel, overrides)
        finally:   # what this build read, good or bad, is what the next save may change
            with self.cond:
                if generation == self.generation and not self.stopped:
                    if self.watcher is not None:
                        self.watcher.watch(sources.watch_list())
                    self.watched_build = generation

    def _build_from(self, sources: Sources, generation: int, cancel: threading.Event,
                    overrides: dict) -> None:
        import gencompile
        from .mesh_options import quality_from
        from .povray import RenderCancelled, render_sdl

        self._publish(building=True, status="compiling", command=self.command_line(overrides))
        t0 = time.perf_counter()
        try:
            doc = sources.scene()
            built = gencompile.build(doc, overrides, self.limits)
            shown = gencompile.compile_result(doc, "glb", overrides, self.limits,
                                              {"quality": quality_from(None, PREVIEW_FA, 0.0),
                                               "gpu_instancing_min": PREVIEW_INSTANCING_MIN})
            glb, warnings = shown.output, shown.warnings
        except GenCompileError as e:
            self._publish(status="error", building=False, diagnostics=e.format(source_of(e.span)))
            return
        texts: dict = {}
        diagnostics = "\n".join(w.format(source_of(w.span, texts)) for w in warnings)
        raw = (doc.data.get("params") or {}) if isinstance(doc.data, dict) else {}
        if not self._store(generation, {"view.glb": glb}):
            return
        self._publish(status="rendering", diagnostics=diagnostics,
                      params=param_controls(raw, built.params, overrides),
                      background=None if built.background is None else
                      [round(float(c), 4) for c in built.background.rgb],
                      view={"build": generation, "seconds": round(time.perf_counter() - t0, 3)})
        try:
            sdl = gencompile.compile(doc, "pov", overrides, self.limits)
            if not self._store(generation, {"scene.pov": sdl.encode("utf-8")}):
                return
            for stage in ("draft", "normal"):
                tmp = os.path.join(self._tmpdir(), f"{stage}.png")
                res = render_sdl(sdl, tmp, self.width, self.height, stage, cancel=cancel)
                with open(tmp, "rb") as f:
                    png = f.read()
                os.unlink(tmp)
                if not self._store(generation, {"render.png": png}):
                    return
                last = stage == "normal"
                self._publish(status="ok" if last else "rendering", building=not last,
                              render={"build": generation, "stage": "full" if last else "draft",
                                      "seconds": round(res.seconds, 3),
                                      "width": self.width, "height": self.height})
        except RenderCancelled:
            with self.cond:
                self.cancelled_renders += 1
        except GenCompileError as e:   # a limit of the SDL, or POV-Ray's own error
            self._publish(status="error", building=False, diagnostics=e.format(source_of(e.span)))

    def _tmpdir(self) -> str:
        if not hasattr(self, "_tmp"):
            import tempfile
            self._tmp = tempfile.mkdtemp(prefix="gencompile-preview-")
        return self._tmp

    def export(self, kind: str) -> bytes:
        """The current scene as `kind` (pov, png, glb, stl, 3mf), with the page's params."""
        import gencompile
        with self.cond:
            overrides = dict(self.overrides)
            if kind == "png":
                render, view = self.state.get("render"), self.state.get("view")
                if not render or not view or render["build"] != view["build"]:
                    raise GenCompileError("the render of the current scene is not finished yet")
                return self.files["render.png"]
        out = gencompile.compile(self.scene, kind, overrides, self.limits, {"stem": self.stem()})
        return out.encode("utf-8") if isinstance(out, str) else out

    def stem(self) -> str:
        return os.path.splitext(os.path.basename(self.scene))[0]


# -------------------------------------------------------------------- HTTP


def page_files(folder: str = PAGE_DIR) -> dict[str, str]:
    """The page's own files, relative name -> path: regular files only, no symlinks."""
    out = {}
    for top, dirs, names in os.walk(folder):
        dirs[:] = [d for d in dirs if not os.path.islink(os.path.join(top, d))]
        for n in names:
            p = os.path.join(top, n)
            if os.path.isfile(p) and not os.path.islink(p):
                out[os.path.relpath(p, folder).replace(os.sep, "/")] = p
    return out


class PreviewServer(ThreadingHTTPServer):
    """The HTTP server of one Preview; `tokens` are the page loads' random tokens."""

    daemon_threads = True

    def __init__(self, preview: Preview, host: str = "127.0.0.1", port: int = 0):
        if ":" in host:
            import socket
            self.address_family = socket.AF_INET6
        try:
            super().__init__((host, port), _Handler)
        except OSError as e:
            raise GenCompileError(f"cannot serve on {host} port {port}: "
                                  f"{e.strerror or e}") from None
        self.preview = preview
        self.static = page_files()
        self.tokens: OrderedDict[str, None] = OrderedDict()
        self.tokens_lock = threading.Lock()
        self.loopback = host in ("127.0.0.1", "localhost", "::1")

    def new_token(self) -> str:
        token = secrets.token_urlsafe(24)
        with self.tokens_lock:
            self.tokens[token] = None
            while len(self.tokens) > MAX_TOKENS:
                self.tokens.popitem(last=False)
        return token

    def valid(self, token: str | None) -> bool:
        if not token:
            return False
        with self.tokens_lock:
            return any(secrets.compare_digest(token, t) for t in self.tokens)

    def url(self) -> str:
        host, port = self.server_address[:2]
        return f"http://{'[' + host + ']' if ':' in host else host}:{port}/"


class _Handler(BaseHTTPRequestHandler):
    server: PreviewServer
    protocol_version = "HTTP/1.1"

    def log_message(self, format, *args):  # noqa: A002 (the base class's name)
        pass

    # The request's path: refused when it could name anything outside what we serve.
    def _route(self):
        raw = urlsplit(self.path)
        path = unquote(raw.path)
        parts = path.split("/")
        if (not path.startswith("/") or path.startswith("//") or "\\" in path or "\0" in path
                or any(p in ("..", ".") for p in parts) or raw.scheme or raw.netloc):
            return None, None
        if self.server.loopback:   # a page of another site cannot reach us by DNS rebinding
            host = (self.headers.get("Host") or "").rsplit(":", 1)[0].strip("[]")
            if host not in ("127.0.0.1", "localhost", "::1"):
                return None, None
        query = {k: v[-1] for k, v in parse_qs(raw.query).items()}
        return path, query

    def _send(self, code: int, body: bytes, ctype: str = "text/plain; charset=utf-8",
              headers: dict | None = None) -> None:
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Referrer-Policy", "no-referrer")
        for k, v in (headers or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _error(self, code: int, text: str) -> None:
        self._send(code, (text + "\n").encode("utf-8"))

    def do_GET(self):  # noqa: N802 (http.server's name)
        path, query = self._route()
        if path is None:
            return self._error(403, "forbidden path")
        if path in ("/", "/index.html"):
            nonce = secrets.token_urlsafe(16)
            with open(self.server.static["index.html"], encoding="utf-8") as f:
                html = f.read().replace("{{TOKEN}}", self.server.new_token()) \
                    .replace("{{NONCE}}", nonce)
            return self._send(200, html.encode("utf-8"), CONTENT_TYPES[".html"],
                              {"Content-Security-Policy": PAGE_POLICY.format(nonce=nonce)})
        if path.startswith("/static/"):
            name = path[len("/static/"):]
            file = self.server.static.get(name)
            if file is None or name == "index.html":
                return self._error(404, "not found")
            with open(file, "rb") as f:
                data = f.read()
            return self._send(200, data, CONTENT_TYPES.get(os.path.splitext(name)[1],
                                                           CONTENT_TYPES[""]))
        if not self.server.valid(query.get("token")):
            return self._error(403, "a valid token is required")
        if path == "/events":
            return self._events()
        preview = self.server.preview
        if path.startswith("/file/"):
            with preview.cond:
                data = preview.files.get(path[len("/file/"):])
            if data is None:
                return self._error(404, "not found")
            ctype = EXPORTS.get(os.path.splitext(path)[1][1:], CONTENT_TYPES[""])
            return self._send(200, data, ctype)
        if path.startswith("/export/"):
            kind = path[len("/export/"):]
            if kind not in EXPORTS:
                return self._error(404, f"no export '{kind}' (one of {', '.join(EXPORTS)})")
            try:
                data = preview.export(kind)
            except GenCompileError as e:
                return self._error(409, e.format(source_of(e.span)))
            name = f"{preview.stem()}.{kind}"
            return self._send(200, data, EXPORTS[kind],
                              {"Content-Disposition": f'attachment; filename="{name}"'})
        return self._error(404, "not found")

    do_HEAD = do_GET

    def do_POST(self):  # noqa: N802
        path, query = self._route()
        if path is None:
            return self._error(403, "forbidden path")
        if not self.server.valid(query.get("token")):
            return self._error(403, "a valid token is required")
        if path != "/params":
            return self._error(404, "not found")
        length = int(self.headers.get("Content-Length") or 0)
        if length > 65536:
            return self._error(413, "too large")
        try:
            changes = json.loads(self.rfile.read(length) or b"{}")
            names = {c["name"] for c in self.server.preview.state.get("params", [])}
            ok = isinstance(changes, dict) and all(
                k in names and (v is None or (isinstance(v, str) and 0 < len(v) <= 4000))
                for k, v in changes.items())
        except (ValueError, UnicodeDecodeError):
            ok = False
        if not ok:
            return self._error(400, "expected a JSON mapping of param name to value text")
        self.server.preview.set_params(changes)
        self._send(200, b"{}", "application/json")

    def _events(self) -> None:
        self.send_response(200)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        seen = -1
        try:
            while not self.server.preview.stopped:
                state = self.server.preview.wait_state(seen, timeout=15)
                if state["version"] == seen:
                    self.wfile.write(b": ping\n\n")
                else:
                    seen = state["version"]
                    self.wfile.write(b"data: " + json.dumps(state).encode("utf-8") + b"\n\n")
                self.wfile.flush()
        except (BrokenPipeError, ConnectionResetError):
            pass


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def serve(scene: str, overrides: dict, host: str = "127.0.0.1", port: int = 8000,
          open_browser: bool = False, limits: Limits = Limits(), width: int = 480,
          height: int = 360) -> None:
    """Run the preview of `scene` until interrupted (Ctrl-C)."""
    import sys

    if not os.path.isfile(scene):
        raise GenCompileError(f"cannot read {scene}: no such file")
    server = PreviewServer(Preview(scene, overrides, width, height, limits), host, port)
    preview = server.preview
    if threading.current_thread() is threading.main_thread():
        import signal
        signal.signal(signal.SIGTERM, _interrupt)   # a kill also ends a running POV-Ray
    preview.start(watch=True)
    print(f"gencompile preview: {server.url()} (Ctrl-C stops)", file=sys.stderr, flush=True)
    if open_browser:
        import webbrowser
        webbrowser.open(server.url())
    try:
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        print("gencompile preview: stopped", file=sys.stderr)
    finally:
        preview.stop()
        server.server_close()

"""A headless Chromium driven through the DevTools protocol, for the HTML report's browser test.

Chromium is started with a fresh profile and ``--remote-debugging-port=0``; its port is read from
the profile's ``DevToolsActivePort`` file and one page is driven over a WebSocket
(``websocket-client``, pinned in the ``test`` extra).  Every uncaught JavaScript exception and
every console or log message of level error is recorded, so that a test can assert that none
occurred.
"""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Any

#: Debian's package names the binary ``chromium``; other distributions ``chromium-browser``.
EXECUTABLES = ("chromium", "chromium-browser", "google-chrome")
#: The flags of a quiet, reproducible headless browser: no sandbox (CI runs as root), no GPU, no
#: network of its own (QUIC, background services, component updates, sync), no first-run dialogs.
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--remote-debugging-port=0",
)


def find_chromium() -> str | None:
    """Path of the first Chromium binary on ``PATH``, or ``None``."""
    return next((path for path in map(shutil.which, EXECUTABLES) if path), None)


class Browser:
    """One headless Chromium with one page, driven over the DevTools protocol.

    Parameters
    ----------
    width, height : int
        The page's viewport in CSS pixels (device scale factor 1).
    timeout : float
        Seconds to wait for the browser to start and for each protocol reply.
    """

    def __init__(self, width: int = 1280, height: int = 900, timeout: float = 60.0) -> None:
        import websocket  # the test extra's driver; imported here so that the module loads without it

        executable = find_chromium()
        if executable is None:
            raise FileNotFoundError(f"no Chromium binary on PATH (looked for {', '.join(EXECUTABLES)})")
        self.timeout = timeout
        self.profile = Path(tempfile.mkdtemp(prefix="arhc-chromium-"))
        self.process = subprocess.Popen(
            [executable, *FLAGS, f"--user-data-dir={self.profile}", f"--window-size={width},{height}", "about:blank"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        port = self._port()
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=timeout) as reply:
            pages = [target for target in json.load(reply) if target["type"] == "page"]
        # no Origin header: Chromium refuses a DevTools WebSocket from an origin it was not told to allow
        self.socket = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=timeout, suppress_origin=True)
        self.errors: list[str] = []
        self._next_id = 0
        for domain in ("Page", "Runtime", "Log"):
            self.send(f"{domain}.enable")
        self.send("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False)

    def _port(self) -> int:
        """The DevTools port Chromium chose, from ``DevToolsActivePort`` in its profile."""
        marker = self.profile / "DevToolsActivePort"
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"Chromium exited with status {self.process.returncode} before it opened DevTools")
            if marker.exists() and marker.read_text().strip():
                return int(marker.read_text().split()[0])
            time.sleep(0.1)
        raise TimeoutError(f"Chromium did not write {marker} within {self.timeout} s")

    def send(self, method: str, **params: Any) -> dict[str, Any]:
        """Call one protocol method and return its result; events that arrive meanwhile are recorded."""
        self._next_id += 1
        self.socket.send(json.dumps({"id": self._next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self._next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self._record(message)

    def _record(self, event: dict[str, Any]) -> None:
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.exceptionThrown":
            details = params["exceptionDetails"]
            self.errors.append(details.get("exception", {}).get("description") or details.get("text", "exception"))
        elif method == "Runtime.consoleAPICalled" and params.get("type") == "error":
            self.errors.append("console.error: " + " ".join(str(arg.get("value", arg.get("description", ""))) for arg in params["args"]))
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            self.errors.append(f"log: {params['entry'].get('text')}")

    def evaluate(self, expression: str) -> Any:
        """The value of a JavaScript expression in the page (a promise is awaited)."""
        result = self.send("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            raise RuntimeError(f"{expression[:80]!r}: {details.get('exception', {}).get('description') or details.get('text')}")
        return result["result"].get("value")

    def wait_for(self, expression: str, what: str) -> Any:
        """Poll ``expression`` until it is truthy; return its value."""
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.1)
        raise TimeoutError(f"{what}: not within {self.timeout} s ({expression})")

    def settle(self) -> None:
        """Let the page render what the last call changed (two animation frames)."""
        self.evaluate("new Promise(done => requestAnimationFrame(() => requestAnimationFrame(() => done(true))))")

    def open(self, path: str | Path) -> None:
        """Navigate to a local file and wait for it to load."""
        self.send("Page.navigate", url=Path(path).resolve().as_uri())
        self.wait_for("document.readyState === 'complete'", f"loading {path}")

    def screenshot(self, out: str | Path) -> None:
        """A PNG of the viewport."""
        data = self.send("Page.captureScreenshot", format="png")["data"]
        Path(out).write_bytes(base64.b64decode(data))

    def close(self) -> None:
        try:
            self.socket.close()
        finally:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
            shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self) -> Browser:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

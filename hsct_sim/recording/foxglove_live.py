"""Serve messages live over the Foxglove WebSocket protocol (foxglove-sdk), with the bags' own schemas.

A :class:`LiveServer` takes the messages a log takes -- topic, type, CDR bytes, time -- and offers each
topic as a channel in ``cdr`` encoding with its ``ros2msg`` schema from :mod:`hsct_sim.recording.msgdefs`,
exactly as the bag holds it, so one Foxglove layout (``config/foxglove/hsct_layout.json``) opens a bag
and the live stream alike.  The ROS recorder node feeds it every topic it records; ``hsct-sim run
--foxglove`` feeds it a library run.  It listens on 127.0.0.1 unless told another address.

Clients of both subprotocols: foxglove-sdk 0.30's server speaks only ``foxglove.sdk.v1`` (Foxglove's current
name), while Lichtblick, older Foxglove apps and the foxglove-websocket libraries offer ``foxglove.websocket.v1``
-- the same protocol under its former name (Foxglove's stated position; foxglove/ros-foxglove-bridge#382).  So
the SDK server listens on an internal loopback port and :class:`_Relay` takes the clients on the public one:
it accepts either name, opens an ``foxglove.sdk.v1`` connection upstream for each client and passes the frames
both ways unchanged.  A client offering neither is refused (HTTP 400) with a body and a log line saying why.
"""
from __future__ import annotations

import asyncio
import sys
import threading

from .msgdefs import full_name, schema_text

DEFAULT_PORT = 8765            # Foxglove's default WebSocket port
DEFAULT_HOST = "127.0.0.1"     # loopback only unless the user names another address
#: The subprotocols the server accepts (one protocol, two names); the SDK's own is the upstream one.
SUBPROTOCOLS = ("foxglove.websocket.v1", "foxglove.sdk.v1")
_UPSTREAM = "foxglove.sdk.v1"


class LiveServer:
    def __init__(self, port: int = DEFAULT_PORT, host: str = DEFAULT_HOST, name: str = "hsct_sim"):
        try:
            import foxglove
        except ImportError as exc:
            raise RuntimeError("the live Foxglove view needs foxglove-sdk: pip install 'hsct_sim[foxglove]' "
                               "(tools/setup_env.sh VENV --ros installs it)") from exc
        self._foxglove = foxglove
        self._context = foxglove.Context()
        self._server = foxglove.start_server(name=name, host="127.0.0.1", port=0, context=self._context)
        self._relay = _Relay(host, int(port), f"ws://127.0.0.1:{self._server.port}")
        self.host, self.port = host, self._relay.port
        self._channels = {}
        self._latched = {}          # topic -> (msgtype, data, log_ns): sent again for clients that join later
        self._lock = threading.Lock()

    def _channel(self, topic: str, msgtype: str):
        ch = self._channels.get(topic)
        if ch is None:
            fg = self._foxglove
            name = full_name(msgtype)
            ch = self._channels[topic] = fg.Channel(
                topic, message_encoding="cdr", context=self._context,
                schema=fg.Schema(name=name, encoding="ros2msg", data=schema_text(name).encode()))
        return ch

    def publish(self, topic: str, msgtype: str, data: bytes, log_ns: int, latched: bool = False) -> None:
        """Offer one CDR-encoded message (a bag's message bytes) to the connected clients; a ``latched`` one
        (transient-local in ROS: vehicle info, static transforms) is offered again by :meth:`repeat_latched`."""
        with self._lock:
            self._channel(topic, msgtype).log(bytes(data), log_time=int(log_ns))
            if latched:
                self._latched[topic] = (msgtype, bytes(data), int(log_ns))

    def repeat_latched(self) -> None:
        """Send the latched topics' last messages again, for clients that connected since (call periodically)."""
        with self._lock:
            for topic, (msgtype, data, log_ns) in self._latched.items():
                self._channel(topic, msgtype).log(data, log_time=log_ns)

    def close(self) -> None:
        with self._lock:
            for ch in self._channels.values():
                ch.close()
            self._channels.clear()
        self._relay.close()
        self._server.stop()


class _Relay:
    """The public WebSocket endpoint: accepts ``foxglove.websocket.v1`` and ``foxglove.sdk.v1`` clients and
    relays each to the SDK server (see the module docstring); its asyncio loop runs in a thread of its own."""

    def __init__(self, host: str, port: int, upstream: str, say=None):
        self.upstream = upstream
        self.say = say or (lambda text: print(f"hsct_sim Foxglove server: {text}", file=sys.stderr, flush=True))
        self._loop = asyncio.new_event_loop()
        self._started = threading.Event()
        self._error = None
        self._thread = threading.Thread(target=self._run, args=(host, port), name="foxglove-relay", daemon=True)
        self._thread.start()
        self._started.wait(10.0)
        if self._error is not None:
            raise self._error

    def _run(self, host, port):
        asyncio.set_event_loop(self._loop)
        try:
            self._loop.run_until_complete(self._start(host, port))
        except OSError as exc:
            self._error = exc
            self._started.set()
            return
        self._started.set()
        self._loop.run_forever()

    async def _start(self, host, port):
        from websockets.asyncio.server import serve
        self._server = await serve(self._client, host, port, subprotocols=list(SUBPROTOCOLS),
                                   process_request=self._check, max_size=None, compression=None)
        self.port = self._server.sockets[0].getsockname()[1]

    def _check(self, connection, request):
        """Refuse a handshake that offers neither subprotocol, saying why (the SDK only said "handshake failed")."""
        offered = [p.strip() for v in request.headers.get_all("Sec-WebSocket-Protocol") for p in v.split(",")]
        if not set(offered) & set(SUBPROTOCOLS):
            why = (f"refused a client offering subprotocols {offered or 'none'}: this server speaks the Foxglove "
                   f"WebSocket protocol as {' or '.join(SUBPROTOCOLS)}")
            self.say(why)
            return connection.respond(400, why + "\n")
        return None

    async def _client(self, ws):
        from websockets.asyncio.client import connect
        async with connect(self.upstream, subprotocols=[_UPSTREAM], max_size=None, compression=None) as up:
            async def pump(src, dst):
                async for frame in src:
                    await dst.send(frame)
            tasks = [asyncio.ensure_future(pump(ws, up)), asyncio.ensure_future(pump(up, ws))]
            _, pending = await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
            for task in pending:
                task.cancel()

    def close(self) -> None:
        async def stop():
            self._server.close()
            await self._server.wait_closed()
        if self._loop.is_running():
            asyncio.run_coroutine_threadsafe(stop(), self._loop).result(timeout=5)
            self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(timeout=5)


def serve_log(path, port: int = DEFAULT_PORT, host: str = DEFAULT_HOST, rate: float = 1.0, say=print) -> int:
    """Stream a bag's messages to Foxglove clients at ``rate`` times the pace they were logged at (the
    timeline of ``hsct-sim run --foxglove``); latched topics first. Returns the number of messages sent."""
    import time

    from .reader import read_log
    log = read_log(path)
    msgs = sorted(log.messages, key=lambda m: m.log_ns)
    server = LiveServer(port, host)
    say(f"Foxglove: ws://{server.host}:{server.port} (open it in Foxglove with the layout "
        f"config/foxglove/hsct_layout.json); streaming {len(msgs)} messages, Ctrl-C stops")
    sent = 0
    try:
        start, first = time.monotonic(), msgs[0].log_ns if msgs else 0
        last_repeat = start
        latched = {t for t, md in log.channel_metadata.items() if "transient_local" in md.get("offered_qos_profiles", "")}
        for m in msgs:
            delay = start + (m.log_ns - first) / 1e9 / rate - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            server.publish(m.topic, m.msgtype, m.data, m.log_ns, latched=m.topic in latched)
            sent += 1
            if time.monotonic() - last_repeat > 1.0:
                server.repeat_latched()
                last_repeat = time.monotonic()
    except KeyboardInterrupt:
        pass
    finally:
        server.close()
    return sent

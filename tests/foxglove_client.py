"""A minimal Foxglove WebSocket protocol client for the tests: subscribe, decode CDR.

The subprotocol: foxglove.sdk.v1 (foxglove-sdk 0.30's) or foxglove.websocket.v1 (Lichtblick's, older Foxglove
apps', the foxglove-websocket libraries'), the same protocol; the server accepts both.
"""
from __future__ import annotations

import asyncio
import json
import struct
import time


def receive(url: str, topics: set, per_topic: int = 3, timeout_s: float = 20.0, while_waiting=None,
            subprotocol: str = "foxglove.sdk.v1") -> dict:
    """{topic: [decoded message, ...]} (at least ``per_topic`` of each, or what came within ``timeout_s``).

    ``while_waiting()`` is called between receives (a test publishes from it); the loop is bounded in time.
    """
    return asyncio.run(_receive(url, topics, per_topic, timeout_s, while_waiting, subprotocol))


async def _receive(url, topics, per_topic, timeout_s, while_waiting, subprotocol):
    import websockets
    from mcap.records import Schema
    from mcap_ros2.decoder import DecoderFactory

    out = {t: [] for t in topics}
    deadline = time.monotonic() + timeout_s
    async with websockets.connect(url, subprotocols=[subprotocol], open_timeout=5) as ws:
        assert ws.subprotocol == subprotocol
        channels, subscribed, decoders = {}, {}, {}
        while time.monotonic() < deadline and any(len(v) < per_topic for v in out.values()):
            if while_waiting is not None:
                while_waiting()
            try:
                frame = await asyncio.wait_for(ws.recv(), timeout=0.2)
            except asyncio.TimeoutError:
                continue
            if isinstance(frame, str):
                msg = json.loads(frame)
                if msg.get("op") == "advertise":
                    new = []
                    for ch in msg["channels"]:
                        channels[ch["id"]] = ch
                        if ch["topic"] in topics and ch["id"] not in subscribed.values():
                            sid = len(subscribed) + 1
                            subscribed[sid] = ch["id"]
                            assert ch["encoding"] == "cdr" and ch["schemaEncoding"] == "ros2msg"
                            schema = Schema(id=sid, name=ch["schemaName"], encoding="ros2msg", data=ch["schema"].encode())
                            decoders[sid] = (ch["topic"], DecoderFactory().decoder_for("cdr", schema))
                            new.append({"id": sid, "channelId": ch["id"]})
                    if new:
                        await ws.send(json.dumps({"op": "subscribe", "subscriptions": new}))
                continue
            if frame[0] == 0x01:                      # message data: opcode, subscription id, log time ns, payload
                sid, _log_ns = struct.unpack_from("<IQ", frame, 1)
                topic, decode = decoders[sid]
                out[topic].append(decode(frame[13:]))
    return out

"""Issue 25 (Foxglove): the live server serves clients of both names of the Foxglove WebSocket protocol and says
why it refuses one.  Measured on main 93fb286: a client offering ``foxglove.websocket.v1`` (Lichtblick, older
Foxglove apps, the foxglove-websocket libraries) got HTTP 400 and the server logged only "handshake failed".

A real WebSocket client of each subprotocol subscribes and decodes live messages with the bag's schemas.
"""
from __future__ import annotations

import asyncio
import threading

import pytest

from hsct_sim.recording import messages as M
from hsct_sim.recording import topics as T
from hsct_sim.recording.foxglove_live import LiveServer
from hsct_sim.sim.scenario import load_scenario, run_scenario

pytest.importorskip("foxglove")
pytest.importorskip("websockets")


@pytest.fixture(scope="module")
def stream():
    """A live server fed the flight state of a short library run, over and over, until the test ends."""
    import dataclasses

    from hsct_sim.recording.cdr import layout, parse_schema
    from hsct_sim.recording.msgdefs import schema_text
    sc = dataclasses.replace(load_scenario("yaw_doublet"), duration_s=0.5)
    th = run_scenario(sc)
    tables = [t for t in M.time_history_tables(th, sc) if t.topic == T.FLIGHT_STATE]
    server = LiveServer(0)
    stop = threading.Event()
    types = parse_schema(T.TYPES[T.FLIGHT_STATE], schema_text(T.TYPES[T.FLIGHT_STATE]))
    rows = [(t.topic, t.msgtype, layout(types, t.msgtype, t.message(i)).template, int(t.stamps_ns[i]))
            for t in tables for i in range(len(t))]

    def feed():
        while not stop.is_set():
            for topic, msgtype, data, ns in rows:
                server.publish(topic, msgtype, data, ns)
                if stop.wait(0.01):
                    break
    thread = threading.Thread(target=feed, daemon=True)
    thread.start()
    yield server
    stop.set()
    thread.join(5)
    server.close()


@pytest.mark.parametrize("subprotocol", ["foxglove.websocket.v1", "foxglove.sdk.v1"])
def test_a_client_of_each_subprotocol_decodes_live_messages(stream, subprotocol):
    from foxglove_client import receive
    got = receive(f"ws://127.0.0.1:{stream.port}", {T.FLIGHT_STATE}, per_topic=5, timeout_s=20,
                  subprotocol=subprotocol)
    states = got[T.FLIGHT_STATE]
    assert len(states) >= 5 and states[0].altitude_ft == pytest.approx(20000.0, abs=50.0)
    assert states[0].header.frame_id == "base_link_frd"


def test_a_refused_handshake_says_why(stream, capfd):
    import websockets
    from websockets.exceptions import InvalidStatus

    async def attempt():
        async with websockets.connect(f"ws://127.0.0.1:{stream.port}", subprotocols=["some.other.v1"],
                                      open_timeout=5):
            pass
    with pytest.raises(InvalidStatus) as err:
        asyncio.run(attempt())
    response = err.value.response
    assert response.status_code == 400 and b"foxglove.websocket.v1 or foxglove.sdk.v1" in response.body
    assert "refused a client offering subprotocols ['some.other.v1']" in capfd.readouterr().err

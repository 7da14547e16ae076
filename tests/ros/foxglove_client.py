"""A minimal client of the Foxglove WebSocket protocol (v1) for the tests, on `websockets`.

It decodes what the server sends with the server's own advertised schemas: mcap-ros2's
decoder built from the advertised ros2msg text (never from our .msg files), JSON as JSON.
"""
from __future__ import annotations

import json
import struct

from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

#: The SDK's server speaks the v1 protocol (the ws-protocol spec's messages) under the name
#: foxglove.sdk.v1 and refuses a client that offers only foxglove.websocket.v1 (HTTP 400).
SUBPROTOCOLS = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
MESSAGE_DATA, TIME = 0x01, 0x02


class FoxgloveClient:
    """Use as a context manager: ``with FoxgloveClient(url) as client: ...``."""

    def __init__(self, url: str, timeout: float = 30.0, raw: bool = False):
        self.url = url
        self._raw = _RawConnection(url, timeout) if raw else None
        self._connect = None if raw else connect(url, subprotocols=SUBPROTOCOLS, open_timeout=timeout,
                                                 max_size=None)
        self.ws = None
        self.timeout = timeout
        self.channels = {}  # topic -> advertised channel
        self.subscriptions = {}  # subscription id -> topic
        self.server_info = None

    def wait_advertised(self, topics) -> dict:
        """Read control messages until every topic in ``topics`` is advertised."""
        while not set(topics) <= set(self.channels):
            self._handle(self.ws.recv(timeout=self.timeout))
        return self.channels

    def subscribe(self, topics) -> None:
        subs = []
        for topic in topics:
            sub_id = len(self.subscriptions) + 1
            self.subscriptions[sub_id] = topic
            subs.append({"id": sub_id, "channelId": self.channels[topic]["id"]})
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def _handle(self, frame):
        """A text frame is JSON control; a binary one (topic, log time ns, payload) or a time."""
        if isinstance(frame, str):
            msg = json.loads(frame)
            if msg["op"] == "advertise":
                self.channels.update({c["topic"]: c for c in msg["channels"]})
            elif msg["op"] == "serverInfo":
                self.server_info = msg
            return None
        if frame[0] == MESSAGE_DATA:
            sub_id, log_time = struct.unpack_from("<IQ", frame, 1)
            return self.subscriptions[sub_id], log_time, bytes(frame[13:])
        if frame[0] == TIME:
            return "time", struct.unpack_from("<Q", frame, 1)[0], b""
        return None

    def messages(self):
        """(topic or 'time', log time ns, payload) until the server closes the connection."""
        while True:
            try:
                frame = self.ws.recv(timeout=self.timeout)
            except ConnectionClosed:
                return
            out = self._handle(frame)
            if out is not None:
                yield out

    def decoder(self, topic: str):
        """A function bytes -> decoded message, from the schema advertised for ``topic``."""
        from mcap.records import Schema
        from mcap_ros2.decoder import DecoderFactory

        ch = self.channels[topic]
        if ch["encoding"] == "json":
            return json.loads
        schema = Schema(id=ch["id"], name=ch["schemaName"], encoding=ch["schemaEncoding"], data=ch["schema"].encode())
        return DecoderFactory().decoder_for(ch["encoding"], schema)

    def drain(self) -> int:
        """Raw mode: read the socket in bulk until the server closes it; bytes read."""
        return self._raw.drain()

    def __enter__(self) -> "FoxgloveClient":
        self.ws = self._raw or self._connect.__enter__()
        return self

    def __exit__(self, *exc):
        if self._raw is not None:
            self._raw.close()
            return False
        return self._connect.__exit__(*exc)


class _RawConnection:
    """A bare RFC 6455 client on a socket (the benchmark's light client): frames are parsed
    only while the control messages matter; ``drain`` then reads without parsing."""

    def __init__(self, url: str, timeout: float):
        import base64
        import os
        import socket
        from urllib.parse import urlparse

        u = urlparse(url)
        self.sock = socket.create_connection((u.hostname, u.port), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET / HTTP/1.1\r\nHost: {u.hostname}:{u.port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n"
                           f"Sec-WebSocket-Protocol: {', '.join(SUBPROTOCOLS)}\r\n\r\n").encode())
        self.buf = b""
        while b"\r\n\r\n" not in self.buf:
            self.buf += self.sock.recv(4096)
        head, self.buf = self.buf.split(b"\r\n\r\n", 1)
        if b" 101 " not in head.split(b"\r\n", 1)[0]:
            raise ConnectionError(head.decode(errors="replace"))

    def _read(self, n: int) -> bytes:
        while len(self.buf) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self, timeout=None):
        b0, b1 = self._read(2)
        n = b1 & 0x7F
        if n == 126:
            n = struct.unpack(">H", self._read(2))[0]
        elif n == 127:
            n = struct.unpack(">Q", self._read(8))[0]
        payload = self._read(n)
        return payload.decode() if b0 & 0x0F == 1 else payload

    def send(self, text: str):
        import os

        data, mask = text.encode(), os.urandom(4)
        n = len(data)
        head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n))
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def drain(self) -> int:
        total = len(self.buf)
        self.sock.settimeout(None)
        while True:
            chunk = self.sock.recv(1 << 20)
            if not chunk:
                return total
            total += len(chunk)

    def close(self):
        self.sock.close()

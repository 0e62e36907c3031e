"""A client of FlightGear's property server (``fgfs --props=PORT``), to script a flight.

The protocol is line-based text over TCP (FlightGear's ``src/Network/props.cxx``): ``get
PATH``, ``set PATH VALUE``, ``run COMMAND [NAME=VALUE ...]`` (a FlightGear command, e.g.
``dialog-show dialog-name=c208b-icing``), and ``data``, which switches the connection to
raw mode: a ``get`` then answers the bare value, and ``set`` and ``run`` answer nothing.
This client switches to raw mode at once, and follows every ``set`` with a ``get`` of the
same property, so that a write has been applied when :meth:`PropertyClient.set` returns.
FlightGear reads the socket at the channel's rate: 5 Hz for ``--props=PORT``, 60 Hz for
``--props=socket,bi,60,,PORT,tcp``; a batch of requests sent together is answered in one
go (:meth:`PropertyClient.get_many`).
"""

from __future__ import annotations

import socket
import time


class PropertyClient:
    """A connection to a running FlightGear's property server.

    Use it as a context manager, or call :meth:`close`. The connection is switched to raw
    mode (``data``) when it is made.

    Parameters
    ----------
    port : int
        The ``--props`` port.
    host : str
        Where FlightGear runs.
    timeout_sec : float
        How long one answer may take, seconds (also the connection's timeout).
    """

    def __init__(self, port: int, host: str = "127.0.0.1", timeout_sec: float = 10.0) -> None:
        self._socket = socket.create_connection((host, port), timeout=timeout_sec)
        self._buffer = b""
        try:
            self._send("data")
        except OSError:
            self._socket.close()
            raise

    def __enter__(self) -> PropertyClient:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Say goodbye and close the socket."""
        try:
            self._send("quit")
        except OSError:
            pass
        self._socket.close()

    def _send(self, line: str) -> None:
        self._socket.sendall(line.encode("utf-8") + b"\r\n")

    def _line(self) -> str:
        while b"\n" not in self._buffer:
            chunk = self._socket.recv(65536)
            if not chunk:
                raise ConnectionError("FlightGear closed the property connection")
            self._buffer += chunk
        line, _, self._buffer = self._buffer.partition(b"\n")
        return line.decode("utf-8", errors="replace").rstrip("\r")

    def get(self, path: str) -> str:
        """The value of ``path`` as FlightGear prints it ("" for a node without a value).

        Parameters
        ----------
        path : str
            A FlightGear property, e.g. ``/fdm/jsbsim/aero/alpha-deg``.

        Returns
        -------
        str
            Its value as text.
        """
        self._send(f"get {path}")
        return self._line()

    def get_many(self, paths: list[str]) -> list[str]:
        """The values of ``paths``, asked in one batch (FlightGear answers a batch in one frame).

        Parameters
        ----------
        paths : list of str
            FlightGear properties.

        Returns
        -------
        list of str
            Their values as text, in the order of ``paths``.
        """
        self._socket.sendall(b"".join(f"get {p}\r\n".encode() for p in paths))
        return [self._line() for _ in paths]

    def get_floats(self, paths: list[str]) -> list[float]:
        """:meth:`get_many` as numbers (NaN where a node has none).

        Parameters
        ----------
        paths : list of str
            FlightGear properties.

        Returns
        -------
        list of float
            Their values, in the order of ``paths``; NaN where the text is not a number.
        """
        return [_float(v) for v in self.get_many(paths)]

    def get_float(self, path: str) -> float:
        """The value of ``path`` as a number (NaN if it has none).

        Parameters
        ----------
        path : str
            A FlightGear property.

        Returns
        -------
        float
            Its value; NaN where the text is not a number.
        """
        return _float(self.get(path))

    def set(self, path: str, value: object) -> None:
        """Write ``value`` to ``path`` (a bool as true/false), and wait until it is applied.

        Parameters
        ----------
        path : str
            A FlightGear property.
        value : object
            What to write: a bool as ``true``/``false``, anything else as its ``str``.
        """
        text = ("true" if value else "false") if isinstance(value, bool) else str(value)
        self._socket.sendall(f"set {path} {text}\r\nget {path}\r\n".encode())
        self._line()

    def run(self, command: str, **arguments: object) -> bool:
        """Run a FlightGear command with ``NAME=VALUE`` arguments (no spaces in them;
        ``dialog_name`` is sent as ``dialog-name``); whether FlightGear says it succeeded.

        For the answer the connection goes to prompt mode for this one command, where
        FlightGear replies ``<completed>`` or ``*failed*``, and back to raw mode.

        Parameters
        ----------
        command : str
            The FlightGear command, e.g. ``dialog-show``.
        **arguments : object
            Its arguments, each sent as ``NAME=VALUE`` (underscores in the name as hyphens).

        Returns
        -------
        bool
            True if FlightGear answered ``<completed>``.
        """
        args = " ".join(f"{k.replace('_', '-')}={v}" for k, v in arguments.items())
        self._socket.sendall(f"prompt\r\nrun {command} {args}".rstrip().encode() + b"\r\ndata\r\nget /sim\r\n")
        answer = self._line()  # the prompt, then the command's answer
        self._line()  # the raw get: the channel is back in data mode
        return "<completed>" in answer

    def exit(self) -> None:
        """Ask FlightGear to exit (its ``exit`` command); it closes the connection."""
        self._send("run exit")

    def wait_for(self, path: str, predicate, timeout_sec: float, poll_sec: float = 0.2) -> str:
        """Poll ``path`` until ``predicate(value)`` holds; the value, or ``TimeoutError``.

        Parameters
        ----------
        path : str
            A FlightGear property.
        predicate : callable
            ``predicate(value)`` with the value as text (:meth:`get`): true when done.
        timeout_sec : float
            How long to poll, seconds; past it ``TimeoutError``, naming the last value.
        poll_sec : float, optional
            The pause between two reads, seconds.

        Returns
        -------
        str
            The first value for which ``predicate`` held.
        """
        deadline = time.monotonic() + timeout_sec
        while True:
            value = self.get(path)
            if predicate(value):
                return value
            if time.monotonic() > deadline:
                raise TimeoutError(f"{path} = {value!r} after {timeout_sec} s")
            time.sleep(poll_sec)


def _float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return float("nan")

"""One line from a child process's pipe, byte by byte, with a timeout (the stream tests and the
co-simulation server's tests: a tool must answer each line before the next is written, so the
reader may never block on more than the line it waits for)."""
import os
import select


def read_line(stream, timeout_s=5.0):
    """One line of `stream` (a pipe's file object) decoded, or None if none arrives in time or
    the pipe closes first."""
    data = b""
    fd = stream.fileno()
    while not data.endswith(b"\n"):
        ready, _, _ = select.select([fd], [], [], timeout_s)
        if not ready:
            return None
        chunk = os.read(fd, 1)
        if not chunk:
            return None
        data += chunk
    return data.decode()

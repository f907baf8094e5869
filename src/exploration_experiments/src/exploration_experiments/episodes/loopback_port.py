"""Free TCP ports on 127.0.0.1 for the per-episode ROS masters."""
import socket
import threading

_lock = threading.Lock()
_handed_out = set()


def free_loopback_port():
    """A port nobody listens on now, never the same twice in this process.

    The kernel picks it (bind to port 0); remembering the ones handed out keeps two
    parallel episodes from racing for the same port before their masters bind it.
    """
    with _lock:
        for _ in range(100):
            with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
                probe.bind(("127.0.0.1", 0))
                port = probe.getsockname()[1]
            if port not in _handed_out:
                _handed_out.add(port)
                return port
    raise RuntimeError("could not find a free port on 127.0.0.1")

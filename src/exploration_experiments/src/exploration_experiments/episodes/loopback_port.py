"""Loopback addresses and free TCP ports for the per-episode ROS graphs.

Each episode gets an address of its own in 127.0.0.0/8 (ROS_IP / ROS_HOSTNAME / ROS_MASTER_URI), and
every process of the episode binds to it (doc/loopback_only.md): a stale registration on a master,
an URI whose port another process took since, then reaches nothing or a process of the same episode,
never one of a parallel episode."""
import random
import socket
import threading

_lock = threading.Lock()
_handed_out = set()
_addresses_handed_out = set()
_random = random.SystemRandom()


def bound_ipv4_addresses(proc_net_tcp="/proc/net/tcp"):
    """The local addresses of every IPv4 TCP socket of this network namespace (any user's), as dotted quads."""
    out = set()
    try:
        with open(proc_net_tcp) as handle:
            next(handle, None)
            for line in handle:
                local = line.split()[1]
                out.add(socket.inet_ntoa(bytes.fromhex(local.split(":")[0])[::-1]))
    except OSError:
        pass
    return out


def free_loopback_address():
    """An address in 127.0.0.0/8 no TCP socket of the machine is bound to, never the same twice in this
    process. Outside 127.0.0.0/16, where 127.0.0.1 (localhost) and Debian's 127.0.1.1 (the host name)
    live; .0 and .255 last bytes are left out."""
    with _lock:
        taken = bound_ipv4_addresses() | _addresses_handed_out
        for _ in range(1000):
            address = "127.%d.%d.%d" % (_random.randint(1, 254), _random.randint(0, 255), _random.randint(1, 254))
            if address not in taken:
                _addresses_handed_out.add(address)
                return address
    raise RuntimeError("could not find a free address in 127.0.0.0/8")


def free_loopback_port(address="127.0.0.1"):
    """A port nobody listens on at `address` now, never the same (address, port) twice in this process.

    The kernel picks it (bind to port 0); remembering the ones handed out keeps two
    parallel episodes from racing for the same port before their masters bind it.
    """
    with _lock:
        for _ in range(100):
            with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
                probe.bind((address, 0))
                port = probe.getsockname()[1]
            if (address, port) not in _handed_out:
                _handed_out.add((address, port))
                return port
    raise RuntimeError("could not find a free port on %s" % address)

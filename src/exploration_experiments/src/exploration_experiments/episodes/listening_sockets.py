"""The TCP sockets a process listens on, from /proc: its socket inodes (/proc/PID/fd) matched against
the LISTEN rows of /proc/PID/net/tcp and tcp6. What the loopback-only test checks an episode with
(doc/loopback_only.md)."""
import os
import socket

LISTEN = "0A"


def _address(hex_address):
    raw = bytes.fromhex(hex_address)
    if len(raw) == 4:
        return socket.inet_ntop(socket.AF_INET, raw[::-1])
    # /proc prints an IPv6 address as four host-order 32-bit words.
    return socket.inet_ntop(socket.AF_INET6, b"".join(raw[i:i + 4][::-1] for i in range(0, 16, 4)))


def listening_rows(table_text):
    """{inode: (address, port)} of the LISTEN rows of a /proc/net/tcp or tcp6 table."""
    out = {}
    for line in table_text.splitlines()[1:]:
        fields = line.split()
        if len(fields) < 10 or fields[3] != LISTEN:
            continue
        address, port = fields[1].split(":")
        out[int(fields[9])] = (_address(address), int(port, 16))
    return out


def socket_inodes(pid):
    """Inodes of the sockets process pid has open (empty when it is gone or not ours)."""
    out = set()
    folder = "/proc/%d/fd" % pid
    try:
        names = os.listdir(folder)
    except OSError:
        return out
    for name in names:
        try:
            target = os.readlink(os.path.join(folder, name))
        except OSError:
            continue
        if target.startswith("socket:["):
            out.add(int(target[len("socket:["):-1]))
    return out


def listening_addresses(pid):
    """[(address, port)] the process listens on, IPv4 and IPv6."""
    inodes = socket_inodes(pid)
    if not inodes:
        return []
    rows = {}
    for table in ("tcp", "tcp6"):
        try:
            with open("/proc/%d/net/%s" % (pid, table)) as handle:
                rows.update(listening_rows(handle.read()))
        except OSError:
            continue
    return sorted(rows[i] for i in inodes if i in rows)


def is_loopback(address):
    return address.startswith("127.") or address == "::1"

"""Listening sockets from /proc: the table parser on sample rows, and this process's own socket."""
import os
import socket

from exploration_experiments.episodes.listening_sockets import is_loopback, listening_addresses, listening_rows

TCP = """  sl  local_address rem_address   st tx_queue rx_queue tr tm->when retrnsmt   uid  timeout inode
   0: 0100007F:A3F1 00000000:0000 0A 00000000:00000000 00:00000000 00000000     0        0 111 1 0 100 0 0 10 0
   1: 00000000:1F90 00000000:0000 0A 00000000:00000000 00:00000000 00000000     0        0 222 1 0 100 0 0 10 0
   2: 0100007F:A3F1 0100007F:C000 01 00000000:00000000 00:00000000 00000000     0        0 333 1 0 100 0 0 10 0
   3: 4D00007F:0050 00000000:0000 0A 00000000:00000000 00:00000000 00000000     0        0 444 1 0 100 0 0 10 0
"""
TCP6 = """  sl  local_address                         remote_address                        st tx_queue rx_queue tr tm->when retrnsmt   uid  timeout inode
   0: 00000000000000000000000001000000:0016 00000000000000000000000000000000:0000 0A 00000000:00000000 00:00000000 00000000     0        0 555 1 0 100 0 0 10 0
   1: 00000000000000000000000000000000:0017 00000000000000000000000000000000:0000 0A 00000000:00000000 00:00000000 00000000     0        0 666 1 0 100 0 0 10 0
"""


def test_rows_in_listen_state_with_their_addresses():
    assert listening_rows(TCP) == {111: ("127.0.0.1", 0xA3F1), 222: ("0.0.0.0", 8080), 444: ("127.0.0.77", 80)}
    assert listening_rows(TCP6) == {555: ("::1", 22), 666: ("::", 23)}


def test_loopback_addresses():
    assert is_loopback("127.0.0.1") and is_loopback("127.200.3.4") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("::") and not is_loopback("10.0.0.1")


def test_this_process_listening_socket_is_found():
    with socket.socket() as server:
        server.bind(("127.0.0.1", 0))
        server.listen(1)
        port = server.getsockname()[1]
        found = listening_addresses(os.getpid())
        # env.sh's preload may have moved the bind to its ROS_HOSTNAME address: whatever the kernel says.
        assert (server.getsockname()[0], port) in found

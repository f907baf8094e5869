"""The preload library moves wildcard and 127.0.0.1 binds to the graph's loopback address, and leaves
every other bind, and graphs named by a non-loopback address, alone. Each case binds in a fresh
Python process with the library preloaded and reports the address the kernel bound."""
import json
import os
import subprocess
import sys

import pytest

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
LIBRARY = os.path.join(WS, "devel", "lib", "libloopback_bind.so")
# "6:HOST" binds an IPv6 socket, "6only:HOST" one with IPV6_V6ONLY set, anything else an IPv4 one.
PROBE = ("import json, socket, sys\n"
         "out = []\n"
         "for host in sys.argv[1:]:\n"
         "    kind, _, name = host.partition(':') if host.startswith('6') else ('', '', host)\n"
         "    s = socket.socket(socket.AF_INET6 if kind else socket.AF_INET)\n"
         "    if kind: s.setsockopt(socket.IPPROTO_IPV6, socket.IPV6_V6ONLY, int(kind == '6only'))\n"
         "    s.bind((name, 0)); out.append(s.getsockname()[0]); s.close()\n"
         "print(json.dumps(out))\n")


def bound(hosts, **variables):
    env = {k: v for k, v in os.environ.items() if k not in ("ROS_IP", "ROS_HOSTNAME", "LD_PRELOAD")}
    env.update(variables, LD_PRELOAD=LIBRARY)
    done = subprocess.run([sys.executable, "-c", PROBE] + list(hosts), env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=30)
    assert done.returncode == 0, done.stderr
    assert "cannot be preloaded" not in done.stderr, done.stderr
    return json.loads(done.stdout)


@pytest.fixture(autouse=True)
def built():
    assert os.path.isfile(LIBRARY), "build the workspace first (catkin_make): %s is missing" % LIBRARY


def test_wildcard_and_localhost_binds_move_to_ros_hostname():
    assert bound(["0.0.0.0", "127.0.0.1", ""], ROS_HOSTNAME="127.31.4.5", ROS_IP="127.31.4.5") == ["127.31.4.5"] * 3


def test_ros_ip_alone_names_the_graph():
    assert bound(["0.0.0.0"], ROS_IP="127.9.8.7") == ["127.9.8.7"]


def test_ros_hostname_wins_over_ros_ip_as_roscpp_advertises_it():
    assert bound(["0.0.0.0"], ROS_HOSTNAME="127.1.2.3", ROS_IP="127.3.2.1") == ["127.1.2.3"]


def test_localhost_stands_for_127_0_0_1():
    assert bound(["0.0.0.0"], ROS_HOSTNAME="localhost") == ["127.0.0.1"]


def test_an_explicit_other_address_is_left_alone():
    assert bound(["127.0.0.2"], ROS_HOSTNAME="127.31.4.5") == ["127.0.0.2"]


def test_a_networked_graph_keeps_the_wildcard():
    assert bound(["0.0.0.0"], ROS_HOSTNAME="somehost.example") == ["0.0.0.0"]
    assert bound(["0.0.0.0"], ROS_IP="10.1.2.3") == ["0.0.0.0"]
    assert bound(["0.0.0.0"]) == ["0.0.0.0"]


def test_ipv6_wildcard_and_loopback_binds_move_to_the_mapped_ipv4_graph_address():
    assert bound(["6:::", "6:::1"], ROS_HOSTNAME="127.31.4.5") == ["::ffff:127.31.4.5"] * 2


def test_a_v6_only_socket_gets_ipv6_loopback():
    assert bound(["6only:::"], ROS_HOSTNAME="127.31.4.5") == ["::1"]


def test_an_ipv6_loopback_graph_keeps_both_families_on_loopback():
    assert bound(["6:::", "0.0.0.0"], ROS_HOSTNAME="::1") == ["::1", "127.0.0.1"]
    assert bound(["6:::"], ROS_HOSTNAME="ip6-localhost") == ["::1"]


def test_a_networked_graph_keeps_the_ipv6_wildcard():
    assert bound(["6:::"], ROS_HOSTNAME="somehost.example") == ["::"]
    assert bound(["6:::"], ROS_IP="fe80::1") == ["::"]

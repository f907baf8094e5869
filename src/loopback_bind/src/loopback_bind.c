/* bind() interposed through LD_PRELOAD: an IPv4 bind to the wildcard address (0.0.0.0) or to
 * 127.0.0.1 goes to the graph's loopback address instead, so every server socket of a ROS process
 * listens on that address only (README.md).
 *
 * Why: roscpp's XML-RPC server (xmlrpcpp) always binds 0.0.0.0 and its TCPROS server binds 127.0.0.1
 * whatever ROS_IP says, when ROS_IP / ROS_HOSTNAME is a loopback address; rospy and rosmaster already
 * bind to ROS_IP. The graph's address is ROS_HOSTNAME (what roscpp advertises in its URIs) when set,
 * else ROS_IP; "localhost" stands for 127.0.0.1, "ip6-localhost" for ::1. Anything else (a real host
 * name or address: a graph across machines) leaves every bind as it is.
 * IPv6 (ROS_IPV6=on makes roscpp bind "::"): a bind to :: or ::1 goes to ::1 when the graph is ::1, and
 * to the IPv4-mapped graph address (::ffff:127.a.b.c, reachable over the same loopback) when the graph
 * is IPv4; a v6-only socket, which cannot take a mapped address, gets ::1. An IPv4 wildcard bind in an
 * IPv6 loopback graph goes to 127.0.0.1. */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <dlfcn.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*bind_function)(int, const struct sockaddr*, socklen_t);

/* The graph's loopback address, IPv4 (family AF_INET) or IPv6 (AF_INET6). */
struct graph_address {
  int family;
  struct in_addr v4;
  struct in6_addr v6;
};

static int loopback_of(const char* name, struct graph_address* out) {
  if (strcmp(name, "localhost") == 0) name = "127.0.0.1";
  if (strcmp(name, "ip6-localhost") == 0) name = "::1";
  if (strncmp(name, "127.", 4) == 0 && inet_pton(AF_INET, name, &out->v4) == 1) {
    out->family = AF_INET;
    return 1;
  }
  if (inet_pton(AF_INET6, name, &out->v6) == 1 && IN6_IS_ADDR_LOOPBACK(&out->v6)) {
    out->family = AF_INET6;
    return 1;
  }
  return 0;
}

/* 1 and the address when the environment names a loopback graph address, else 0. */
static int graph_address(struct graph_address* out) {
  const char* hostname = getenv("ROS_HOSTNAME");
  if (hostname && *hostname) return loopback_of(hostname, out);
  const char* ip = getenv("ROS_IP");
  if (ip && *ip) return loopback_of(ip, out);
  return 0;
}

static int v6_only(int fd) {
  int on = 0;
  socklen_t length = sizeof on;
  return getsockopt(fd, IPPROTO_IPV6, IPV6_V6ONLY, &on, &length) == 0 && on;
}

int bind(int fd, const struct sockaddr* address, socklen_t length) {
  static bind_function real_bind = NULL;
  if (!real_bind) real_bind = (bind_function)dlsym(RTLD_NEXT, "bind");
  struct graph_address graph;
  if (address && address->sa_family == AF_INET && length >= (socklen_t)sizeof(struct sockaddr_in)) {
    struct sockaddr_in moved;
    memcpy(&moved, address, sizeof moved);
    const in_addr_t asked = moved.sin_addr.s_addr;
    if ((asked == htonl(INADDR_ANY) || asked == htonl(INADDR_LOOPBACK)) && graph_address(&graph)) {
      moved.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      if (graph.family == AF_INET) moved.sin_addr = graph.v4;
      return real_bind(fd, (const struct sockaddr*)&moved, sizeof moved);
    }
  }
  if (address && address->sa_family == AF_INET6 && length >= (socklen_t)sizeof(struct sockaddr_in6)) {
    struct sockaddr_in6 moved;
    memcpy(&moved, address, sizeof moved);
    const int wildcard_or_loopback =
        IN6_IS_ADDR_UNSPECIFIED(&moved.sin6_addr) || IN6_IS_ADDR_LOOPBACK(&moved.sin6_addr);
    if (wildcard_or_loopback && graph_address(&graph)) {
      moved.sin6_addr = in6addr_loopback;
      if (graph.family == AF_INET && !v6_only(fd)) {
        /* ::ffff:a.b.c.d */
        memset(&moved.sin6_addr, 0, sizeof moved.sin6_addr);
        moved.sin6_addr.s6_addr[10] = 0xff;
        moved.sin6_addr.s6_addr[11] = 0xff;
        memcpy(&moved.sin6_addr.s6_addr[12], &graph.v4, 4);
      }
      return real_bind(fd, (const struct sockaddr*)&moved, sizeof moved);
    }
  }
  return real_bind(fd, address, length);
}

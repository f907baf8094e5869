/* bind() interposed through LD_PRELOAD: an IPv4 bind to the wildcard address (0.0.0.0) or to
 * 127.0.0.1 goes to the graph's loopback address instead, so every server socket of a ROS process
 * listens on that address only (README.md).
 *
 * Why: roscpp's XML-RPC server (xmlrpcpp) always binds 0.0.0.0 and its TCPROS server binds 127.0.0.1
 * whatever ROS_IP says, when ROS_IP / ROS_HOSTNAME is a loopback address; rospy and rosmaster already
 * bind to ROS_IP. The graph's address is ROS_HOSTNAME (what roscpp advertises in its URIs) when set,
 * else ROS_IP; "localhost" stands for 127.0.0.1. Anything else (a real host name or address: a graph
 * across machines) leaves every bind as it is. */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <dlfcn.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*bind_function)(int, const struct sockaddr*, socklen_t);

static int loopback_of(const char* name, struct in_addr* out) {
  if (strcmp(name, "localhost") == 0) name = "127.0.0.1";
  if (strncmp(name, "127.", 4) != 0) return 0;
  return inet_pton(AF_INET, name, out) == 1;
}

/* 1 and the address when the environment names a loopback graph address, else 0. */
static int graph_address(struct in_addr* out) {
  const char* hostname = getenv("ROS_HOSTNAME");
  if (hostname && *hostname) return loopback_of(hostname, out);
  const char* ip = getenv("ROS_IP");
  if (ip && *ip) return loopback_of(ip, out);
  return 0;
}

int bind(int fd, const struct sockaddr* address, socklen_t length) {
  static bind_function real_bind = NULL;
  if (!real_bind) real_bind = (bind_function)dlsym(RTLD_NEXT, "bind");
  if (address && address->sa_family == AF_INET && length >= (socklen_t)sizeof(struct sockaddr_in)) {
    struct sockaddr_in moved;
    memcpy(&moved, address, sizeof moved);
    struct in_addr target;
    const in_addr_t asked = moved.sin_addr.s_addr;
    if ((asked == htonl(INADDR_ANY) || asked == htonl(INADDR_LOOPBACK)) && graph_address(&target)) {
      moved.sin_addr = target;
      return real_bind(fd, (const struct sockaddr*)&moved, sizeof moved);
    }
  }
  return real_bind(fd, address, length);
}

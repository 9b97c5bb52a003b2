#include "flyaware/mavlink/transport.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

namespace flyaware::mavlink {
namespace {

Error fail(const std::string& what) {
  return makeError(ErrorCode::kInvalidArgument, what);
}
Error sysFail(const std::string& what) {
  return fail(what + ": " + std::strerror(errno));
}

Result<sockaddr_in> resolve(const std::string& host, const std::string& port, bool passive) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = passive ? AI_PASSIVE : 0;
  addrinfo* res = nullptr;
  const int rc = getaddrinfo(host.empty() ? nullptr : host.c_str(), port.c_str(), &hints, &res);
  if (rc != 0 || !res)
    return fail("cannot resolve \"" + host + ":" + port + "\": " + gai_strerror(rc));
  sockaddr_in a{};
  std::memcpy(&a, res->ai_addr, sizeof a);
  freeaddrinfo(res);
  return a;
}

// "HOST:PORT" (HOST may be empty, PORT a number) into its parts.
bool splitHostPort(const std::string& s, std::string* host, std::string* port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos)
    return false;
  *host = s.substr(0, colon);
  *port = s.substr(colon + 1);
  if (port->empty() || port->find_first_not_of("0123456789") != std::string::npos)
    return false;
  const long p = std::stol(*port);
  return p > 0 && p < 65536;
}

class UdpTransport : public Transport {
 public:
  UdpTransport(int fd, std::string url, bool fixed_remote, sockaddr_in remote)
      : fd_(fd),
        url_(std::move(url)),
        fixed_(fixed_remote),
        remote_(remote),
        have_remote_(fixed_remote) {}
  ~UdpTransport() override { ::close(fd_); }

  Result<std::vector<std::uint8_t>> read() override {
    std::vector<std::uint8_t> out;
    std::uint8_t buf[2048];
    for (;;) {
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n =
          ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED)
          return out;
        return sysFail("udp read from " + url_);
      }
      if (!fixed_) {
        remote_ = from;
        have_remote_ = true;
      }
      out.insert(out.end(), buf, buf + n);
    }
  }

  Result<bool> write(const std::vector<std::uint8_t>& bytes) override {
    if (bytes.empty())
      return true;
    if (!have_remote_)
      return fail("udp " + url_ + ": nobody to send to yet (no datagram received)");
    const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                               reinterpret_cast<const sockaddr*>(&remote_), sizeof remote_);
    if (n < 0)
      return errno == ECONNREFUSED ? Result<bool>(false)
                                   : Result<bool>(sysFail("udp send to " + url_));
    return static_cast<std::size_t>(n) == bytes.size();
  }

  std::string describe() const override { return url_; }

 private:
  int fd_;
  std::string url_;
  bool fixed_;
  sockaddr_in remote_;
  bool have_remote_;
};

class SerialTransport : public Transport {
 public:
  SerialTransport(int fd, std::string url) : fd_(fd), url_(std::move(url)) {}
  ~SerialTransport() override { ::close(fd_); }

  Result<std::vector<std::uint8_t>> read() override {
    std::vector<std::uint8_t> out;
    std::uint8_t buf[1024];
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
        return out;
      if (n < 0)
        return sysFail("serial read from " + url_);
      if (n == 0)
        return out;
      out.insert(out.end(), buf, buf + n);
    }
  }

  Result<bool> write(const std::vector<std::uint8_t>& bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
        return false;  // the port's buffer is full: this frame is dropped, as a radio would
      if (n < 0)
        return sysFail("serial write to " + url_);
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

  std::string describe() const override { return url_; }

 private:
  int fd_;
  std::string url_;
};

Result<std::unique_ptr<Transport>> openUdp(const std::string& url) {
  const std::string rest = url.substr(6);  // after "udp://"
  const auto at = rest.find('@');
  std::string bhost, bport, rhost, rport;
  if (!splitHostPort(rest.substr(0, at), &bhost, &bport))
    return fail("udp url \"" + url +
                "\": need udp://[BIND_HOST]:BIND_PORT@[REMOTE_HOST][:REMOTE_PORT]");
  bool fixed = false;
  sockaddr_in remote{};
  if (at != std::string::npos && at + 1 < rest.size()) {
    const std::string r = rest.substr(at + 1);
    if (!splitHostPort(r, &rhost, &rport))
      return fail("udp url \"" + url + "\": the remote \"" + r + "\" is not HOST:PORT");
    auto a = resolve(rhost, rport, false);
    if (!a)
      return a.error();
    remote = a.value();
    fixed = true;
  }
  auto local = resolve(bhost, bport, true);
  if (!local)
    return local.error();
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0)
    return sysFail("udp socket");
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local.value()), sizeof(sockaddr_in)) != 0) {
    const Error e = sysFail("udp bind " + bhost + ":" + bport);
    ::close(fd);
    return e;
  }
  return std::unique_ptr<Transport>(new UdpTransport(fd, url, fixed, remote));
}

Result<std::unique_ptr<Transport>> openSerial(const std::string& url, const std::string& spec) {
  static const std::map<long, speed_t> kBauds{
      {57600, B57600},   {115200, B115200},   {230400, B230400},   {460800, B460800},
      {921600, B921600}, {1500000, B1500000}, {2000000, B2000000}, {3000000, B3000000}};
  const auto colon = spec.rfind(':');
  const std::string dev = spec.substr(0, colon);
  const std::string baud_s = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (dev.empty() || baud_s.empty() || baud_s.find_first_not_of("0123456789") != std::string::npos)
    return fail("serial url \"" + url + "\": need serial://DEVICE:BAUD (e.g. /dev/ttyTHS1:921600)");
  const auto baud = kBauds.find(std::stol(baud_s));
  if (baud == kBauds.end())
    return fail("serial url \"" + url + "\": baud " + baud_s + " is not one of 57600 ... 3000000");
  const int fd = ::open(dev.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return sysFail("serial open " + dev);
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const Error e = sysFail("serial " + dev + " is not a terminal");
    ::close(fd);
    return e;
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~(CSTOPB | CRTSCTS);
  ::cfsetispeed(&t, baud->second);
  ::cfsetospeed(&t, baud->second);
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    const Error e = sysFail("serial " + dev + ": setting " + baud_s + " 8N1");
    ::close(fd);
    return e;
  }
  return std::unique_ptr<Transport>(new SerialTransport(fd, url));
}

}  // namespace

Result<std::unique_ptr<Transport>> openTransport(const std::string& url) {
  if (url.rfind("udp://", 0) == 0)
    return openUdp(url);
  if (url.rfind("serial://", 0) == 0)
    return openSerial(url, url.substr(9));
  if (url.rfind("/dev/", 0) == 0)
    return openSerial(url, url);
  return fail("unknown link url \"" + url + "\": udp://... or serial:///dev/...:BAUD");
}

}  // namespace flyaware::mavlink

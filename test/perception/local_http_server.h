// A local HTTP/1.1 test server for the perception clients: it stands in for the remote
// OpenAI-compatible VLM API (and the mask server), speaks real HTTP over a loopback socket, and
// answers each request with the next scripted reply (status, body, delay). It records every
// request so a test can assert what the client sent.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace flyaware::perception::test {

class LocalHttpServer {
 public:
  struct Reply {
    int status = 200;
    std::string body;
    double delay_s = 0.0;  ///< before answering (a slow server)
  };
  struct Request {
    std::string head;  ///< request line and headers
    std::string body;
  };

  LocalHttpServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a));
    socklen_t len = sizeof(a);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    ::listen(fd_, 8);
    thread_ = std::thread([this] { loop(); });
  }
  ~LocalHttpServer() {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    ::close(fd_);
  }

  std::string baseUrl() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }
  void push(Reply r) {
    std::lock_guard<std::mutex> l(m_);
    replies_.push_back(std::move(r));
  }
  std::vector<Request> requests() const {
    std::lock_guard<std::mutex> l(m_);
    return requests_;
  }

 private:
  void loop() {
    while (true) {
      {
        std::lock_guard<std::mutex> l(m_);
        if (stop_)
          return;
      }
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0)
        continue;
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c >= 0) {
        serve(c);
        ::close(c);
      }
    }
  }

  void serve(int c) {
    std::string data;
    char buf[8192];
    std::size_t header_end = std::string::npos, content_length = 0;
    while (true) {
      pollfd p{c, POLLIN, 0};
      if (::poll(&p, 1, 2000) <= 0)
        return;
      const ssize_t n = ::recv(c, buf, sizeof(buf), 0);
      if (n <= 0)
        return;
      data.append(buf, static_cast<std::size_t>(n));
      if (header_end == std::string::npos) {
        header_end = data.find("\r\n\r\n");
        if (header_end != std::string::npos) {
          std::string lower = data.substr(0, header_end);
          for (char& ch : lower)
            ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          const std::size_t k = lower.find("content-length:");
          if (k != std::string::npos)
            content_length = std::stoul(lower.substr(k + 15));
        }
      }
      if (header_end != std::string::npos && data.size() >= header_end + 4 + content_length)
        break;
    }
    Reply r;
    {
      std::unique_lock<std::mutex> l(m_);
      requests_.push_back({data.substr(0, header_end), data.substr(header_end + 4)});
      if (!replies_.empty()) {
        r = replies_.front();
        replies_.pop_front();
      } else {
        r = {500, "{\"error\":{\"message\":\"no scripted reply\"}}", 0.0};
      }
      // A slow answer: wait (or stop early when the server shuts down).
      cv_.wait_for(l, std::chrono::duration<double>(r.delay_s), [this] { return stop_; });
    }
    const std::string out =
        "HTTP/1.1 " + std::to_string(r.status) +
        " X\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(r.body.size()) +
        "\r\nConnection: close\r\n\r\n" + r.body;
    ::send(c, out.data(), out.size(), MSG_NOSIGNAL);
  }

  int fd_ = -1;
  int port_ = 0;
  mutable std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::deque<Reply> replies_;
  std::vector<Request> requests_;
  std::thread thread_;
};

}  // namespace flyaware::perception::test

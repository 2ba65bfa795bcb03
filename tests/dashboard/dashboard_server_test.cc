// The dashboard's web server on loopback: the page, the stream, the token,
// and requests that misbehave.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "umbra/dashboard/page.h"
#include "umbra/dashboard/server.h"

namespace umbra::dashboard {
namespace {

using Clock = std::chrono::steady_clock;

// A raw TCP client, so that tests can also send what no browser would.
class Client {
 public:
  explicit Client(std::uint16_t port, int receive_buffer_bytes = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer_bytes > 0) {
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
    }
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  }
  ~Client() { ::close(fd_); }
  bool connected() const { return connected_; }
  void Send(const std::string& bytes) const {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return;
      sent += static_cast<std::size_t>(n);
    }
  }
  /// Reads until `done(received)` holds, the peer closes, or the deadline.
  /// Returns whether `done` held.
  bool ReadUntil(const std::function<bool(const std::string&)>& done,
                 std::chrono::milliseconds within) {
    const auto deadline = Clock::now() + within;
    while (!done(received_)) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[65536];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
      if (n <= 0) {
        closed_ = true;
        return done(received_);
      }
      received_.append(chunk, static_cast<std::size_t>(n));
    }
    return true;
  }
  /// Reads and throws away whatever has arrived, without waiting.
  void Drain() {
    char chunk[65536];
    while (::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT) > 0) {
    }
  }
  /// Reads a whole response (the server closes after each one).
  std::string Response(std::chrono::milliseconds within = std::chrono::seconds(5)) {
    ReadUntil([this](const std::string&) { return closed_; }, within);
    return received_;
  }
  bool closed() const { return closed_; }
  const std::string& received() const { return received_; }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool closed_ = false;
  std::string received_;
};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string Post(std::uint16_t port, const std::string& path, const std::string& body,
                 const std::string& token) {
  Client c(port);
  std::string request =
      "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n";
  if (!token.empty()) request += "X-Umbra-Token: " + token + "\r\n";
  request += "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  c.Send(request);
  return c.Response();
}

std::string Get(std::uint16_t port, const std::string& path) {
  Client c(port);
  c.Send("GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  return c.Response();
}

// Waits until `condition` holds, or the deadline.
bool Eventually(const std::function<bool()>& condition, std::chrono::milliseconds within) {
  const auto deadline = Clock::now() + within;
  while (!condition()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

TEST(DashboardServer, ServesThePageWithAPolicyThatForbidsOtherHosts) {
  Server server({}, Page(), nullptr);
  const std::string response = Get(server.port(), "/");
  EXPECT_TRUE(Contains(response, "HTTP/1.1 200")) << response.substr(0, 200);
  EXPECT_TRUE(Contains(response, "Content-Type: text/html"));
  EXPECT_TRUE(Contains(
      response, "Content-Security-Policy: default-src 'none'; script-src 'self' 'unsafe-inline'"));
  EXPECT_TRUE(Contains(response, "connect-src 'self'"));
  EXPECT_TRUE(Contains(response, "function UmbraMap("));
  EXPECT_FALSE(Contains(response, "http://")) << "the page names a network URL";
  EXPECT_TRUE(Contains(Get(server.port(), "/nothing"), "HTTP/1.1 404"));
}

TEST(DashboardServer, BootScriptCarriesTheKeptMissionAndFrame) {
  Server server({}, "page", nullptr);
  EXPECT_TRUE(Contains(Get(server.port(), "/boot.js"),
                       R"(window.UMBRA_BOOT = {"mission": null, "frame": null, "kept": {}};)"));
  server.PublishMission(R"({"version":7})");
  server.PublishFrame(R"({"t":3})");
  server.Keep("history", "[[0,1]]");
  EXPECT_TRUE(Eventually(
      [&] {
        return Contains(
            Get(server.port(), "/boot.js"),
            R"(window.UMBRA_BOOT = {"mission": {"version":7}, "frame": {"t":3}, "kept": {"history": [[0,1]]}};)");
      },
      std::chrono::seconds(5)));
}

TEST(DashboardServer, TheUrlCarriesTheTokenAndAPortWasChosen) {
  Server server({}, "page", nullptr);
  EXPECT_GT(server.port(), 0);
  EXPECT_EQ(server.token().size(), 32u);
  EXPECT_EQ(server.url(),
            "http://127.0.0.1:" + std::to_string(server.port()) + "/?token=" + server.token());
  Server other({}, "page", nullptr);
  EXPECT_NE(other.token(), server.token());
}

TEST(DashboardServer, ControlWithoutTheTokenIsForbiddenAndNeverReachesTheHandler) {
  std::atomic<int> calls{0};
  Server server({}, "page", [&](std::string_view, std::string_view) {
    ++calls;
    return Reply{};
  });
  EXPECT_TRUE(
      Contains(Post(server.port(), "/api/command", R"({"action":"stop"})", ""), "HTTP/1.1 403"));
  EXPECT_TRUE(Contains(Post(server.port(), "/api/command", R"({"action":"stop"})", "0123"),
                       "HTTP/1.1 403"));
  std::string wrong = server.token();
  wrong.back() = wrong.back() == 'a' ? 'b' : 'a';
  EXPECT_TRUE(Contains(Post(server.port(), "/api/command", "{}", wrong), "HTTP/1.1 403"));
  EXPECT_EQ(calls.load(), 0);
}

TEST(DashboardServer, ControlWithTheTokenGetsTheHandlersReply) {
  std::string verb_seen, body_seen;
  Server server({}, "page", [&](std::string_view verb, std::string_view body) {
    verb_seen = verb;
    body_seen = body;
    return Reply{409, R"({"error":"busy"})"};
  });
  const std::string response =
      Post(server.port(), "/api/command", R"({"action":"pause","robot":3})", server.token());
  EXPECT_TRUE(Contains(response, "HTTP/1.1 409")) << response;
  EXPECT_TRUE(Contains(response, R"({"error":"busy"})"));
  EXPECT_EQ(verb_seen, "command");
  EXPECT_EQ(body_seen, R"({"action":"pause","robot":3})");
}

TEST(DashboardServer, AHandlerThatThrowsGives500AndTheServerGoesOn) {
  Server server({}, "page",
                [](std::string_view, std::string_view) -> Reply { throw std::runtime_error("x"); });
  EXPECT_TRUE(Contains(Post(server.port(), "/api/command", "{}", server.token()), "HTTP/1.1 500"));
  EXPECT_TRUE(Contains(Get(server.port(), "/"), "HTTP/1.1 200"));
}

TEST(DashboardServer, TheStreamSendsTheMissionEventsAndTheNewestFrame) {
  Server server({}, "page", nullptr);
  server.PublishMission(R"({"version":1})");
  server.PublishEvent(R"({"text":"first"})");
  server.PublishFrame(R"({"t":1})");
  // A client that connects later gets the kept mission, events and frame.
  ASSERT_TRUE(Eventually([&] { return Contains(Get(server.port(), "/api/frame"), R"({"t":1})"); },
                         std::chrono::seconds(5)));
  Client c(server.port());
  c.Send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  ASSERT_TRUE(c.ReadUntil(
      [](const std::string& s) { return Contains(s, "event: frame\ndata: {\"t\":1}\n\n"); },
      std::chrono::seconds(5)))
      << c.received();
  EXPECT_TRUE(Contains(c.received(), "Content-Type: text/event-stream"));
  EXPECT_LT(c.received().find("event: mission\ndata: {\"version\":1}"),
            c.received().find("event: frame"));
  EXPECT_TRUE(Contains(c.received(), "event: event\ndata: {\"text\":\"first\"}"));
  EXPECT_TRUE(Eventually([&] { return server.stream_clients() == 1; }, std::chrono::seconds(5)));
  server.PublishMission(R"({"version":2})");
  server.PublishFrame(R"({"t":2})");
  EXPECT_TRUE(c.ReadUntil([](const std::string& s) { return Contains(s, "data: {\"t\":2}"); },
                          std::chrono::seconds(5)));
  EXPECT_TRUE(Contains(c.received(), "data: {\"version\":2}"));
}

TEST(DashboardServer, KeptDocumentsAreServedByNameAndReplaced) {
  Server server({}, "page", nullptr);
  EXPECT_TRUE(Contains(Get(server.port(), "/api/history"), "HTTP/1.1 404"));
  server.Keep("history", "[1]");
  server.Keep("history", "[1,2]");
  EXPECT_TRUE(
      Eventually([&] { return Contains(Get(server.port(), "/api/history"), "\r\n\r\n[1,2]"); },
                 std::chrono::seconds(5)));
  for (const char* bad : {"", "a/b", "frame", "../x"})
    EXPECT_THROW(server.Keep(bad, "{}"), std::invalid_argument) << bad;
}

TEST(DashboardServer, MalformedRequestsGet400AndTheServerKeepsServing) {
  Server server({}, "page", nullptr);
  for (const std::string junk :
       {"NOT HTTP AT ALL\r\n\r\n", "GET / HTTP/9\r\n\r\n", "\x01\x02\x03\r\n\r\n",
        "GET / HTTP/1.1\r\nContent-Length: -4\r\n\r\n"}) {
    Client c(server.port());
    c.Send(junk);
    EXPECT_TRUE(Contains(c.Response(), "HTTP/1.1 400")) << "for " << junk;
  }
  EXPECT_TRUE(Contains(Get(server.port(), "/"), "HTTP/1.1 200"));
  EXPECT_TRUE(Contains(Post(server.port(), "/other", "{}", ""), "HTTP/1.1 405"));
}

TEST(DashboardServer, OversizedRequestsAreRefusedByName) {
  ServerOptions options;
  options.max_request_bytes = 4096;
  Server server(options, "page", [](std::string_view, std::string_view) { return Reply{}; });
  const std::string big_body(100000, 'x');
  EXPECT_TRUE(
      Contains(Post(server.port(), "/api/command", big_body, server.token()), "HTTP/1.1 413"));
  Client c(server.port());
  c.Send("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(10000, 'y') + "\r\n\r\n");
  EXPECT_TRUE(Contains(c.Response(), "HTTP/1.1 431"));
  EXPECT_TRUE(Contains(Get(server.port(), "/"), "HTTP/1.1 200"));
}

TEST(DashboardServer, ConnectionsBeyondTheLimitGet503AndServiceResumesWhenTheyClose) {
  ServerOptions options;
  options.max_connections = 4;
  Server server(options, "page", nullptr);
  std::vector<std::unique_ptr<Client>> streams;
  for (int i = 0; i < 4; ++i) {
    streams.push_back(std::make_unique<Client>(server.port()));
    streams.back()->Send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  }
  ASSERT_TRUE(Eventually([&] { return server.stream_clients() == 4; }, std::chrono::seconds(5)));
  EXPECT_TRUE(Contains(Get(server.port(), "/"), "HTTP/1.1 503"));
  streams.clear();
  server.PublishFrame("{}");  // a write finds the closed streams
  EXPECT_TRUE(Eventually([&] { return Contains(Get(server.port(), "/"), "HTTP/1.1 200"); },
                         std::chrono::seconds(5)));
}

TEST(DashboardServer, AClientThatNeverReadsIsDroppedAndDoesNotHoldTheOthers) {
  ServerOptions options;
  options.io_timeout_s = 0.5;
  Server server(options, "page", nullptr);
  Client stuck(server.port(), 4096);
  stuck.Send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  Client reader(server.port());
  reader.Send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  ASSERT_TRUE(Eventually([&] { return server.stream_clients() == 2; }, std::chrono::seconds(5)));
  const std::string filler(200000, 'f');
  for (int i = 0; i < 50; ++i)
    server.PublishFrame("{\"i\":" + std::to_string(i) + ",\"pad\":\"" + filler + "\"}");
  server.PublishFrame(R"({"i":"last"})");
  EXPECT_TRUE(
      reader.ReadUntil([](const std::string& s) { return Contains(s, R"(data: {"i":"last"})"); },
                       std::chrono::seconds(10)));
  // Once the socket's buffers are full, the stuck client's write times out
  // and it is dropped (frames go on arriving meanwhile, as in a run).
  int published = 0;
  auto next_frame = Clock::now();
  EXPECT_TRUE(Eventually(
      [&] {
        if (Clock::now() >= next_frame) {  // 200 frames a second of 200 kB: a heavy run's stream
          server.PublishFrame("{\"pad\":\"" + filler + "\"}");
          ++published;
          next_frame += std::chrono::milliseconds(5);
        }
        reader.Drain();  // the other client goes on reading
        return server.stream_clients() == 1;
      },
      std::chrono::seconds(10)))
      << published << " frames published, " << server.stream_clients() << " stream clients";
}

TEST(DashboardServer, ARequestThatNeverCompletesIsClosedAfterTheTimeout) {
  ServerOptions options;
  options.io_timeout_s = 0.3;
  Server server(options, "page", nullptr);
  Client slow(server.port());
  slow.Send("GET / HTTP/1.1\r\nHost: 127");
  slow.Response(std::chrono::seconds(5));
  EXPECT_TRUE(slow.closed());
  EXPECT_FALSE(Contains(slow.received(), "200"));
  EXPECT_TRUE(Contains(Get(server.port(), "/"), "HTTP/1.1 200"));
}

TEST(DashboardFlag, ParsesAPortOrAnAddressAndPort) {
  const ServerOptions a = ParseDashboardFlag("8080");
  EXPECT_EQ(a.address, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
  const ServerOptions b = ParseDashboardFlag("0.0.0.0:9000");
  EXPECT_EQ(b.address, "0.0.0.0");
  EXPECT_EQ(b.port, 9000);
  for (const char* bad : {"", "abc", "70000", ":80", "myhost:80", "1.2.3.4:", "80x"}) {
    try {
      ParseDashboardFlag(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(Contains(e.what(), std::string("'") + bad + "'") ||
                  Contains(e.what(), "not an IP address"))
          << e.what();
    }
  }
}

TEST(DashboardServer, ItsThreadRunsAtTheNiceValueAsked) {
  const int base = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()));
  ServerOptions options;
  options.thread_nice = 7;
  std::atomic<int> nice{-100};
  Server server(options, "page", [&](std::string_view, std::string_view) {
    nice =
        ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()));  // runs on the server's thread
    return Reply{};
  });
  EXPECT_TRUE(Contains(Post(server.port(), "/api/x", "{}", server.token()), "HTTP/1.1 200"));
  EXPECT_EQ(nice.load(), std::max(base, 7));  // never raised above what it had
  EXPECT_EQ(::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid())), base)
      << "the caller's thread changed";
  options.thread_nice = 20;
  EXPECT_THROW(Server(options, "page", nullptr), std::invalid_argument);
}

TEST(DashboardServer, APortInUseIsNamedInTheError) {
  Server first({}, "page", nullptr);
  ServerOptions options;
  options.port = first.port();
  try {
    Server second(options, "page", nullptr);
    ADD_FAILURE() << "bound a port in use";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "127.0.0.1:" + std::to_string(first.port()))) << e.what();
  }
}

}  // namespace
}  // namespace umbra::dashboard

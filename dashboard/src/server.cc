#include "umbra/dashboard/server.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <list>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "umbra/core/check.h"

namespace umbra::dashboard {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr std::size_t kKeptEvents = 200;
// A stream client that falls this far behind on events is dropped.
constexpr std::size_t kMaxQueuedEvents = 1000;
constexpr std::string_view kPageSecurity =
    "default-src 'none'; script-src 'self' 'unsafe-inline'; style-src 'unsafe-inline'; connect-src "
    "'self'";

std::string RandomToken() {
  std::random_device device;
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char chunk[9];
    std::snprintf(chunk, sizeof chunk, "%08x", static_cast<unsigned>(device()));
    token += chunk;
  }
  return token;
}

// Compares without an early exit, so response times do not leak the token.
bool SameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string SseMessage(std::string_view event, std::string_view json) {
  std::string text = "event: ";
  text += event;
  text += "\ndata: ";
  text += json;  // JSON from nlohmann's dump() has no raw newlines
  text += "\n\n";
  return text;
}

}  // namespace

void ServerOptions::Validate() const {
  boost::system::error_code ec;
  net::ip::make_address(address, ec);
  if (ec) throw std::invalid_argument("dashboard address '" + address + "' is not an IP address");
  ThrowUnless(max_connections >= 2, "dashboard max_connections", ">= 2", max_connections);
  ThrowUnless(max_request_bytes >= 1024, "dashboard max_request_bytes", ">= 1024",
              static_cast<double>(max_request_bytes));
  ThrowUnless(thread_nice >= 0 && thread_nice <= 19, "dashboard thread_nice", "in [0, 19]",
              thread_nice);
  RequireFinitePositive("dashboard io_timeout_s", io_timeout_s);
}

ServerOptions ParseDashboardFlag(const std::string& text) {
  ServerOptions options;
  const std::size_t colon = text.rfind(':');
  const std::string port_text = colon == std::string::npos ? text : text.substr(colon + 1);
  if (colon != std::string::npos) options.address = text.substr(0, colon);
  char* end = nullptr;
  const long port = port_text.empty() ? -1 : std::strtol(port_text.c_str(), &end, 10);
  if (port < 0 || port > 65535 || end == nullptr || *end != '\0' || options.address.empty()) {
    throw std::invalid_argument(
        "--dashboard must be PORT or ADDR:PORT (e.g. 8080 or 127.0.0.1:8080), got '" + text + "'");
  }
  options.port = static_cast<std::uint16_t>(port);
  options.Validate();
  return options;
}

class Session;

struct detail::ServerImpl {
  explicit ServerImpl(const ServerOptions& o) : options(o) {}

  // Declared first, destroyed last: handlers destroyed with io touch it.
  std::atomic<std::size_t> connections{0};
  std::atomic<std::size_t> stream_count{0};
  net::io_context io{1};
  ServerOptions options;
  std::string page;
  ControlHandler on_control;
  std::string token = RandomToken();
  tcp::acceptor acceptor{io};
  std::uint16_t port = 0;
  std::thread thread;
  bool stopping = false;
  // Owned by the io thread:
  std::string mission;
  std::string frame;
  std::deque<std::string> events;
  std::map<std::string, std::string> kept;  ///< GET /api/<name>
  std::list<std::weak_ptr<Session>> sessions;
  std::list<std::shared_ptr<Session>> streams;

  void Accept();
  template <class Fn>
  void ForEachStream(Fn fn);
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, detail::ServerImpl& server)
      : stream_(std::move(socket)), server_(server) {
    ++server_.connections;
  }
  ~Session() {
    --server_.connections;
    if (streaming_) --server_.stream_count;
  }

  void Start(bool over_limit) {
    if (over_limit) {
      Respond(http::status::service_unavailable, "application/json",
              R"({"error":"too many connections"})");
      return;
    }
    parser_.emplace();
    const auto limit = static_cast<std::uint32_t>(server_.options.max_request_bytes);
    parser_->header_limit(limit);
    parser_->body_limit(limit);
    stream_.expires_after(Timeout());
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->OnRead(ec); });
  }

  void Close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.socket().close(ignored);
  }

  /// Stream clients: queue one message; frames replace an older unsent frame.
  void Send(std::string_view event, const std::string& json) {
    if (event == "frame") {
      pending_frame_ = SseMessage(event, json);
    } else {
      if (queued_.size() >= kMaxQueuedEvents) return Drop();
      queued_.push_back(SseMessage(event, json));
    }
    WriteNext();
  }

 private:
  std::chrono::steady_clock::duration Timeout() const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(server_.options.io_timeout_s));
  }

  void OnRead(beast::error_code ec) {
    if (ec == http::error::body_limit) {
      return Respond(http::status::payload_too_large, "application/json",
                     R"({"error":"request body too large"})");
    }
    if (ec == http::error::header_limit) {
      return Respond(http::status::request_header_fields_too_large, "application/json",
                     R"({"error":"request header too large"})");
    }
    if (ec == beast::error::timeout || ec == http::error::end_of_stream ||
        ec == net::error::operation_aborted || ec == net::error::eof ||
        ec == net::error::connection_reset) {
      return Close();
    }
    if (ec)
      return Respond(http::status::bad_request, "application/json",
                     R"({"error":"malformed request"})");
    Route(parser_->get());
  }

  void Route(const http::request<http::string_body>& request) {
    const std::string_view target(request.target().data(), request.target().size());
    const std::string_view path = target.substr(0, target.find('?'));
    if (request.method() == http::verb::get) {
      if (path == "/" || path == "/index.html") {
        return Respond(http::status::ok, "text/html; charset=utf-8", server_.page, true);
      }
      if (path == "/events") return StartStream();
      if (path == "/boot.js") {  // the page's first picture, before its load event
        std::string kept;
        for (const auto& [name, json] : server_.kept)
          kept += (kept.empty() ? "\"" : ", \"") + name + "\": " + json;
        return Respond(http::status::ok, "text/javascript",
                       "window.UMBRA_BOOT = {\"mission\": " + Or(server_.mission) +
                           ", \"frame\": " + Or(server_.frame) + ", \"kept\": {" + kept + "}};\n");
      }
      if (path == "/api/frame")
        return Respond(http::status::ok, "application/json", Or(server_.frame));
      if (path == "/api/mission")
        return Respond(http::status::ok, "application/json", Or(server_.mission));
      if (path.starts_with("/api/")) {
        const auto kept = server_.kept.find(std::string(path.substr(5)));
        if (kept != server_.kept.end())
          return Respond(http::status::ok, "application/json", kept->second);
      }
      return Respond(http::status::not_found, "application/json", R"({"error":"no such page"})");
    }
    if (request.method() == http::verb::post && path.starts_with("/api/")) {
      const auto header = request.find("X-Umbra-Token");
      const std::string_view given =
          header == request.end()
              ? std::string_view()
              : std::string_view(header->value().data(), header->value().size());
      if (!SameSecret(given, server_.token)) {
        return Respond(
            http::status::forbidden, "application/json",
            R"j({"error":"control needs the token printed at start (header X-Umbra-Token)"})j");
      }
      Reply reply{404, R"({"error":"no control handler"})"};
      if (server_.on_control) {
        try {
          reply = server_.on_control(path.substr(5), request.body());
        } catch (...) {
          reply = {500, R"({"error":"the control handler failed"})"};
        }
      }
      return Respond(static_cast<http::status>(reply.status), "application/json", reply.json_body);
    }
    Respond(http::status::method_not_allowed, "application/json",
            R"({"error":"method not allowed"})");
  }

  static std::string Or(const std::string& json) { return json.empty() ? "null" : json; }

  void Respond(http::status status, std::string_view type, std::string body, bool page = false) {
    auto response = std::make_shared<http::response<http::string_body>>(status, 11);
    response->set(http::field::content_type, beast::string_view(type.data(), type.size()));
    response->set(http::field::cache_control, "no-store");
    response->set("X-Content-Type-Options", "nosniff");
    if (page)
      response->set("Content-Security-Policy",
                    beast::string_view(kPageSecurity.data(), kPageSecurity.size()));
    response->keep_alive(false);
    response->body() = std::move(body);
    response->prepare_payload();
    stream_.expires_after(Timeout());
    http::async_write(
        stream_, *response,
        [self = shared_from_this(), response](beast::error_code, std::size_t) { self->Close(); });
  }

  void StartStream() {
    streaming_ = true;
    ++server_.stream_count;
    server_.streams.push_back(shared_from_this());
    queued_.push_back(
        "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
        "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\nretry: 1000\n\n");
    if (!server_.mission.empty()) queued_.push_back(SseMessage("mission", server_.mission));
    for (const std::string& e : server_.events) queued_.push_back(SseMessage("event", e));
    if (!server_.frame.empty()) pending_frame_ = SseMessage("frame", server_.frame);
    WriteNext();
  }

  void WriteNext() {
    if (writing_ || closed_) return;
    writing_text_.clear();
    for (std::string& q : queued_) writing_text_ += q;
    queued_.clear();
    writing_text_ += pending_frame_;
    pending_frame_.clear();
    if (writing_text_.empty()) return;
    writing_ = true;
    stream_.expires_after(Timeout());
    net::async_write(stream_, net::buffer(writing_text_),
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->writing_ = false;
                       if (ec) return self->Drop();
                       self->stream_.expires_never();  // an idle stream is not a slow one
                       self->WriteNext();
                     });
  }

  // A stream client that failed or fell behind: close it and forget it.
  void Drop() {
    if (closed_) return;
    closed_ = true;
    Close();
    server_.streams.remove(shared_from_this());
  }

  beast::tcp_stream stream_;
  detail::ServerImpl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  bool streaming_ = false;
  bool writing_ = false;
  bool closed_ = false;
  std::deque<std::string> queued_;
  std::string pending_frame_;
  std::string writing_text_;
};

void detail::ServerImpl::Accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (stopping) return;
    if (!ec) {
      const bool over = connections.load() >= options.max_connections;
      auto session = std::make_shared<Session>(std::move(socket), *this);
      sessions.remove_if([](const std::weak_ptr<Session>& s) { return s.expired(); });
      sessions.push_back(session);
      session->Start(over);
    }
    Accept();
  });
}

template <class Fn>
void detail::ServerImpl::ForEachStream(Fn fn) {
  const auto copy = streams;  // a failed send removes its stream
  for (const auto& s : copy) fn(*s);
}

Server::Server(const ServerOptions& options, std::string page_html, ControlHandler on_control)
    : impl_(std::make_unique<detail::ServerImpl>(options)) {
  options.Validate();
  impl_->page = std::move(page_html);
  impl_->on_control = std::move(on_control);
  const tcp::endpoint endpoint(net::ip::make_address(options.address), options.port);
  beast::error_code ec;
  impl_->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(endpoint, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("dashboard: cannot listen on " + options.address + ":" +
                             std::to_string(options.port) + ": " + ec.message());
  }
  impl_->port = impl_->acceptor.local_endpoint().port();
  impl_->Accept();
  impl_->thread = std::thread([impl = impl_.get()] {
    // Only ever lower: a thread may always do that (best effort).
    const auto self = static_cast<id_t>(::gettid());
    if (impl->options.thread_nice > ::getpriority(PRIO_PROCESS, self)) {
      ::setpriority(PRIO_PROCESS, self, impl->options.thread_nice);
    }
    impl->io.run();
  });
}

Server::~Server() {
  net::post(impl_->io, [impl = impl_.get()] {
    impl->stopping = true;
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    for (const auto& weak : impl->sessions) {
      if (auto s = weak.lock()) s->Close();
    }
    impl->streams.clear();
  });
  impl_->thread.join();
}

std::string Server::url() const {
  return "http://" + impl_->options.address + ":" + std::to_string(impl_->port) +
         "/?token=" + impl_->token;
}

std::uint16_t Server::port() const { return impl_->port; }

const std::string& Server::token() const { return impl_->token; }

void Server::PublishFrame(std::string json) {
  net::post(impl_->io, [impl = impl_.get(), json = std::move(json)] {
    impl->frame = json;
    impl->ForEachStream([&](Session& s) { s.Send("frame", impl->frame); });
  });
}

void Server::PublishMission(std::string json) {
  net::post(impl_->io, [impl = impl_.get(), json = std::move(json)] {
    impl->mission = json;
    impl->ForEachStream([&](Session& s) { s.Send("mission", impl->mission); });
  });
}

void Server::PublishEvent(std::string json) {
  net::post(impl_->io, [impl = impl_.get(), json = std::move(json)] {
    impl->events.push_back(json);
    if (impl->events.size() > kKeptEvents) impl->events.pop_front();
    impl->ForEachStream([&](Session& s) { s.Send("event", json); });
  });
}

void Server::Keep(const std::string& name, std::string json) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
  if (!plain || name == "frame" || name == "mission") {
    throw std::invalid_argument("dashboard: cannot keep a document named '" + name + "'");
  }
  net::post(impl_->io, [impl = impl_.get(), name, json = std::move(json)]() mutable {
    impl->kept[name] = std::move(json);
  });
}

std::size_t Server::stream_clients() const { return impl_->stream_count.load(); }

}  // namespace umbra::dashboard

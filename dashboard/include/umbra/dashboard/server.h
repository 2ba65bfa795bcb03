// The live dashboard's web server: one page, a Server-Sent Events stream of
// the team, and token-guarded control endpoints. No DDS: the supervisor feeds
// it JSON and answers its control requests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace umbra::dashboard {
namespace detail {
struct ServerImpl;
}  // namespace detail

struct ServerOptions {
  /// Interface to listen on; loopback unless the user names another.
  std::string address = "127.0.0.1";
  /// TCP port; 0 picks a free one (Server::port() tells which).
  std::uint16_t port = 0;
  /// Connections served at once (page, stream and API together); beyond
  /// this a new connection gets 503 and is closed.
  std::size_t max_connections = 64;
  /// A request's header and body together, bytes; larger gets 413 or 431.
  std::size_t max_request_bytes = 64 * 1024;
  /// A request must arrive, and each write to a client finish, within this, s.
  /// A stream client that stops reading is dropped after it.
  double io_timeout_s = 10.0;
  /// The server thread's nice value, 0 to 19 (Linux, per thread; only ever
  /// raised from what the process has): the thread yields to the team's
  /// processes when the machine is saturated, so a request flood takes CPU the
  /// team does not need.
  int thread_nice = 10;

  /// Throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// Parses the `--dashboard` flag: "PORT" (loopback) or "ADDR:PORT".
/// Throws std::invalid_argument quoting the text.
ServerOptions ParseDashboardFlag(const std::string& text);

/// What a control endpoint answers.
struct Reply {
  int status = 200;
  std::string json_body = "{}";
};

/// Runs on the server's thread for `POST /api/<verb>` with a valid token:
/// verb (e.g. "command"), and the request body. Must not block for long.
using ControlHandler = std::function<Reply(std::string_view verb, std::string_view body)>;

class Server {
 public:
  /// Binds and starts serving on a thread of its own. `page_html` is served
  /// at `/`. Throws std::runtime_error naming the address when it cannot bind.
  Server(const ServerOptions& options, std::string page_html, ControlHandler on_control);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// http://ADDR:PORT/?token=TOKEN — the page with control rights.
  std::string url() const;
  std::uint16_t port() const;
  /// The secret that control requests carry (header X-Umbra-Token).
  const std::string& token() const;

  /// The latest team frame (JSON); every stream client gets it, or a newer
  /// one: a client still busy with an older frame skips to the newest.
  void PublishFrame(std::string json);
  /// The mission (JSON); kept, sent to every client first, and to all on change.
  void PublishMission(std::string json);
  /// One event (JSON); kept (the last 200) and sent to every client.
  void PublishEvent(std::string json);
  /// Serves `json` at GET /api/<name> from now on (replacing the last one of
  /// that name). `name` is letters, digits and '_'; throws
  /// std::invalid_argument otherwise.
  void Keep(const std::string& name, std::string json);
  /// Stream clients connected now.
  std::size_t stream_clients() const;

 private:
  std::unique_ptr<detail::ServerImpl> impl_;
};

}  // namespace umbra::dashboard

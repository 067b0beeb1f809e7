// `lineloc ui`: the HTTP server of issue 6 (cpp-httplib, one thread per connection from a pool). This is the
// thin shell: routes, headers and bodies; the checks live in request_checks, map_json, static_files, the
// map file in map_store, the daemon stream in live_relay.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "core/common/result.hpp"
#include "tools/ui/ui_options.hpp"

namespace lineloc::tools::ui {

// Binds, calls `on_listening(port)` (the banner), serves until `stop` becomes true (polled; a signal handler
// may set it) and returns.
// A bind failure is an Error such as "cannot bind 127.0.0.1:8321: Address already in use".
Status run_ui_server(const UiConfig& config, const std::function<void(int port)>& on_listening,
                     std::atomic<bool>& stop);

}  // namespace lineloc::tools::ui

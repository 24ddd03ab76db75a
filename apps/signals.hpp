// SIGINT, SIGTERM and SIGHUP (a closed terminal or SSH session) ask the simulator to park
// the platform and stop: the handler only sets a flag that the frame loop reads, so the
// park sequence runs in normal code with the serial port and the log still open. SIGPIPE
// and SIGXFSZ are ignored: a reader of the status output that goes away (`| head`), or a
// log past the file size limit, makes that write fail, which the simulator handles (it
// parks on a failed log write), instead of killing it with the platform raised.
#pragma once

namespace aw::apps {

// Installs the handlers (once); a second signal while stopping is still only a request.
void install_stop_handlers();
bool stop_requested();
// For tests and for programs that run several simulations in one process.
void clear_stop_request();

}  // namespace aw::apps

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
// The signal that asked for the stop, 0 if none did.
int stop_signal_number();
// How many stop signals have come: one after the stop began asks the rest to be cut short.
int stop_signal_count();
// For the end of main, once every output is written and closed: after a stop signal the
// process ends by that signal, with its default action, so that the shell or the service
// manager that sent it sees the program stopped by it (a script's loop of runs ends at
// Ctrl-C instead of going on to the next). Without one, or with a failure's non-zero
// exit_code (a fault before the signal came), returns exit_code.
int end_by_stop_signal(int exit_code);
// For tests and for programs that run several simulations in one process.
void clear_stop_request();

}  // namespace aw::apps

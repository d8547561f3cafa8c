#pragma once
// Long library calls run with the GIL released. Their progress callbacks (an output time, a QR
// interval, a DEM sample) come through here: the GIL is taken only for the call, which runs the
// Python observer, if any, and PyErr_CheckSignals, so Ctrl-C raises KeyboardInterrupt there. A
// Python exception, from the observer or from a signal handler, is kept and sets the stop flag
// the library polls: the run ends cleanly at its next check (and checkpoints where it writes
// files); the Python wrapper raises the exception with the state reached attached.
//
// Construct and destroy with the GIL held; call() with it released (from any thread: Python's
// signal handlers run only in the main thread, so a run whose callbacks come from worker
// threads has its calling thread call check_signals()).
#include <pybind11/pybind11.h>

#include <atomic>

namespace rheochaos::python {

class PythonCallbacks {
 public:
  explicit PythonCallbacks(pybind11::object observer) : observer_(std::move(observer)) {}

  // make_argument() (run with the GIL held) builds the observer's argument; it is not called
  // without an observer. After an exception nothing more is called.
  template <class MakeArgument>
  void call(MakeArgument&& make_argument) {
    if (stop_.load()) return;
    pybind11::gil_scoped_acquire acquire;
    try {
      if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
      if (!observer_.is_none()) observer_(make_argument());
    } catch (pybind11::error_already_set& e) {
      keep(e);
    }
  }

  // With the GIL held, in the thread Python runs signal handlers in (the main thread): a
  // KeyboardInterrupt (or another handler's exception) is kept and stops the run.
  void check_signals() {
    if (stop_.load() || PyErr_CheckSignals() == 0) return;
    pybind11::error_already_set e;
    keep(e);
  }

  [[nodiscard]] const std::atomic<bool>* stop_flag() const { return &stop_; }
  // The exception that stopped the run, or None (GIL held).
  [[nodiscard]] pybind11::object exception() const { return error_; }

 private:
  void keep(pybind11::error_already_set& e) {
    error_ = e.value();
    if (e.trace()) PyException_SetTraceback(error_.ptr(), e.trace().ptr());
    stop_.store(true);
  }

  pybind11::object observer_;
  pybind11::object error_ = pybind11::none();
  std::atomic<bool> stop_{false};
};

}  // namespace rheochaos::python

#pragma once
// The part of a recording the summary needs (sim::MetricSample per row, 80 B), kept in an
// unnamed temporary file next to the results instead of in memory, and replayed once at the
// end of the run by summarise(): memory stays flat however long the run (heli-sim and the
// supervisor record up to 86 400 s). The file has no name (O_TMPFILE, or unlinked at once), so
// nothing is left behind by a crash or a kill.
#include <cstdio>
#include <memory>
#include <string>

#include "heli/sim/summary.hpp"

namespace heli::sim {

class SeriesSpill {
 public:
  /// Opens the temporary file in folder `dir`; throws std::runtime_error naming it.
  explicit SeriesSpill(const std::string& dir);

  /// Appends the row's metric sample (buffered). Throws std::runtime_error on a write error.
  void append(const Row& r);
  /// Pushes the buffer to the file; throws std::runtime_error on a write error (full disk).
  void flush();
  /// The recording for summarise(); its replay reads the file from the start (throws
  /// std::runtime_error on a read error). Call after the last append().
  SeriesView view();

  std::size_t size() const noexcept { return count_; }

 private:
  std::string dir_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::size_t count_{0};
  double t_first_{0.0}, t_second_{0.0}, t_last_{0.0};
};

}  // namespace heli::sim

#pragma once
// The timeline as CSV: a header line, then one line per frame. Columns:
//   seq, stamp_s, motivation, motivation_slope, dopamine_positive, dopamine_negative, dopamine_total,
//   e_<emotion> x6, b_<behavior> x9, p_<emotion> x6, expressed (name), q_<behavior> x9,
//   selected (name), phase
// Numbers are written with 17 significant digits, so reading gives back the same doubles.

#include "conbe/report/timeline.hpp"

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace conbe::report {

[[nodiscard]] std::string timeline_csv_header();
void write_timeline_csv_row(std::ostream& out, const TimelineRow& row);
void write_timeline_csv(std::ostream& out, const std::vector<TimelineRow>& rows);

/// Throws std::runtime_error naming `origin` and the line on a malformed file.
[[nodiscard]] std::vector<TimelineRow> read_timeline_csv(std::istream& in, const std::string& origin);

}  // namespace conbe::report

#pragma once

// The accuracy-vs-time sweep harness every capability plugs into: run each variant of an
// algorithm several times, take the median time, measure its error against a reference, and
// write CSV plus an error-vs-time plot (gnuplot, PNG) into a report folder.

#include <functional>
#include <string>
#include <vector>

namespace appear::bench {

struct SweepOptions {
    std::string outDir = ".";
    bool smoke = false;  // tiny inputs and one repetition: proves the sweep runs (ctest)
    bool quick = false;  // fewer repetitions (scripts/bench --quick, scripts/demo)
    int repetitions() const { return smoke ? 1 : quick ? 3 : 7; }
};

// Parses --out DIR, --smoke, --quick; exits 2 with a usage message otherwise.
SweepOptions parseSweepOptions(int argc, char** argv, const char* description);

// One measured variant.
struct SweepRow {
    std::string family;   // curve the point belongs to, e.g. "exact" or "lattice"
    std::string variant;  // the knob setting, e.g. "truncate=2"
    double seconds = 0;   // median over the repetitions
    double error = 0;     // against the reference, in the sweep's error unit
    std::vector<std::pair<std::string, double>> extra;  // further columns
};

class Sweep {
  public:
    Sweep(std::string name, std::string title, std::string errorLabel, SweepOptions options);

    // Times run() options.repetitions() times (after one warm-up unless smoke), records the
    // median and the error that error() reports for the last run's output.
    void measure(const std::string& family, const std::string& variant,
                 const std::function<void()>& run, const std::function<double()>& error,
                 std::vector<std::pair<std::string, double>> extra = {});

    // Writes <name>.csv and, when gnuplot is installed, <name>.png (log-log error vs time, one
    // curve per family). Prints the table to stdout. Returns false if the plot failed.
    bool write() const;

    const std::vector<SweepRow>& rows() const { return m_rows; }
    // For columns known only after the error pass (e.g. a maximum next to the mean).
    std::vector<SweepRow>& rowsMutable() { return m_rows; }

  private:
    std::string m_name, m_title, m_errorLabel;
    SweepOptions m_options;
    std::vector<SweepRow> m_rows;
};

// Median wall time of run() over options.repetitions() runs, after one warm-up unless smoke.
double timeMedian(const std::function<void()>& run, const SweepOptions& options);

// Median of a non-empty sample.
double median(std::vector<double> v);

}  // namespace appear::bench

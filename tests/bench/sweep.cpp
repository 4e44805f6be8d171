#include "sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <appear/util/timer.h>

namespace appear::bench {

SweepOptions parseSweepOptions(int argc, char** argv, const char* description) {
    SweepOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--smoke")
            o.smoke = true;
        else if (a == "--quick")
            o.quick = true;
        else if (a == "--out" && i + 1 < argc)
            o.outDir = argv[++i];
        else {
            std::cerr << description << "\nusage: " << argv[0]
                      << " [--out DIR] [--quick] [--smoke]\n";
            std::exit(2);
        }
    }
    std::filesystem::create_directories(o.outDir);
    return o;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double timeMedian(const std::function<void()>& run, const SweepOptions& options) {
    if (!options.smoke) run();  // warm-up: caches, lazily built tables, thread pool
    std::vector<double> times;
    for (int r = 0; r < options.repetitions(); ++r) {
        Timer t;
        run();
        times.push_back(t.seconds());
    }
    return median(times);
}

Sweep::Sweep(std::string name, std::string title, std::string errorLabel, SweepOptions options)
    : m_name(std::move(name)),
      m_title(std::move(title)),
      m_errorLabel(std::move(errorLabel)),
      m_options(std::move(options)) {}

void Sweep::measure(const std::string& family, const std::string& variant,
                    const std::function<void()>& run, const std::function<double()>& error,
                    std::vector<std::pair<std::string, double>> extra) {
    const double seconds = timeMedian(run, m_options);
    m_rows.push_back({family, variant, seconds, error(), std::move(extra)});
    const SweepRow& row = m_rows.back();
    std::printf("  %-10s %-22s median %9.4f s   %s %.6g\n", family.c_str(), variant.c_str(),
                row.seconds, m_errorLabel.c_str(), row.error);
    std::fflush(stdout);
}

bool Sweep::write() const {
    const std::string base = m_options.outDir + "/" + m_name;
    {
        std::ofstream csv(base + ".csv");
        csv << "family,variant,median_seconds,error";
        if (!m_rows.empty())
            for (const auto& [k, v] : m_rows.front().extra) csv << "," << k;
        csv << "\n";
        for (const SweepRow& r : m_rows) {
            csv << r.family << "," << r.variant << "," << r.seconds << "," << r.error;
            for (const auto& [k, v] : r.extra) csv << "," << v;
            csv << "\n";
        }
    }
    std::map<std::string, std::vector<const SweepRow*>> families;
    for (const SweepRow& r : m_rows) families[r.family].push_back(&r);
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,560 noenhanced font 'sans,11'\n"
       << "set output '" << base << ".png'\n"
       << "set title '" << m_title << " (median of " << m_options.repetitions() << " runs)'\n"
       << "set xlabel 'time [s]'\nset ylabel '" << m_errorLabel << "'\n"
       << "set logscale xy\nset grid\nset key outside right\nset datafile separator ','\n"
       << "plot ";
    bool first = true;
    for (const auto& [family, rows] : families) {
        if (!first) gp << ", ";
        first = false;
        gp << "'" << base << ".csv' skip 1 using (strcol(1) eq '" << family
           << "' ? $3 : 1/0):4 with linespoints pt 7 title '" << family << "', '' skip 1 using "
           << "(strcol(1) eq '" << family
           << "' ? $3 : 1/0):4:(strcol(2)) with labels offset 1,0.7 font ',8' notitle";
    }
    gp << "\n";
    const std::string script = base + ".gp";
    std::ofstream(script) << gp.str();
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        std::fprintf(stderr, "sweep: gnuplot not installed; wrote %s.csv only\n", base.c_str());
        return false;
    }
    const int rc = std::system(("gnuplot '" + script + "' 2>/dev/null").c_str());
    std::filesystem::remove(script);
    if (rc != 0) std::fprintf(stderr, "sweep: gnuplot failed for %s\n", script.c_str());
    std::printf("sweep %s: %s.csv, %s.png\n", m_name.c_str(), base.c_str(), base.c_str());
    return rc == 0;
}

}  // namespace appear::bench

#include <appear/util/progress.h>

#include <algorithm>
#include <cmath>

namespace appear {

ProgressCounter::ProgressCounter(ProgressCallback callback, std::string stage, int64_t total,
                                 double step)
    : m_callback(std::move(callback)),
      m_stage(std::move(stage)),
      m_total(std::max<int64_t>(total, 1)),
      m_stepItems(std::max<int64_t>(1, static_cast<int64_t>(std::ceil(step * double(m_total))))),
      m_nextReport(m_stepItems) {
    if (m_callback) m_callback(0.0, m_stage);
}

void ProgressCounter::add(int64_t n) {
    if (!m_callback) return;
    const int64_t done = m_done.fetch_add(n) + n;
    int64_t next = m_nextReport.load();
    if (done < next) return;
    // One thread wins the right to report this step; the others go on working.
    if (!m_nextReport.compare_exchange_strong(next, done + m_stepItems)) return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (!m_finished) m_callback(std::min(1.0, double(done) / double(m_total)), m_stage);
}

void ProgressCounter::finish() {
    if (!m_callback) return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_finished) return;
    m_finished = true;
    m_callback(1.0, m_stage);
}

}  // namespace appear

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include "s2sim/eval/scene_runner.h"

namespace s2sim::eval {

struct RunLog::File {
  std::shared_ptr<spdlog::logger> logger;
};

RunLog::RunLog(const std::string& path) : file_(std::make_shared<File>()) {
  // Appended to: a resumed run's log keeps the interrupted run's lines.
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, /*truncate=*/false);
  file_->logger = std::make_shared<spdlog::logger>("run", sink);
  file_->logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  file_->logger->flush_on(spdlog::level::info);
}

void RunLog::info(const std::string& line) const {
  file_->logger->info("{}", line);
}
void RunLog::warn(const std::string& line) const {
  file_->logger->warn("{}", line);
}
void RunLog::error(const std::string& line) const {
  file_->logger->error("{}", line);
}

}  // namespace s2sim::eval

#include "pipeline/io/parallel_writer.h"

#include <algorithm>
#include <utility>

namespace surfcap {

ParallelWriter::ParallelWriter(OutputSet& files, int max_pending)
    : files_(files), max_pending_(std::max(1, max_pending)), buffers_(static_cast<size_t>(max_pending_)) {}

ParallelWriter::~ParallelWriter() {
  try {
    tasks_.wait();
  } catch (...) {
  }
}

void ParallelWriter::Ply(const std::string& path, const PlyMesh& mesh) {
  Run(path, [&mesh](OutputSet& files, int index, std::string& buffer) {
    PlyPieces pieces(mesh);
    files.Write(index, [&]() -> const std::string* { return pieces.Next(buffer) ? &buffer : nullptr; });
  });
}

void ParallelWriter::File(const std::string& path, std::function<std::string()> make) {
  Run(path, [make = std::move(make)](OutputSet& files, int index, std::string& buffer) {
    buffer = make();
    files.Write(index, buffer);
  });
}

void ParallelWriter::Flush() {
  tasks_.wait();
  running_ = 0;
}

void ParallelWriter::Run(const std::string& path, Job job) {
  if (running_ >= max_pending_) Flush();
  const int index = files_.Open(path);
  std::string* buffer = &buffers_[running_++];
  tasks_.run([this, index, buffer, job = std::move(job)] { job(files_, index, *buffer); });
}

}  // namespace surfcap

#pragma once
// Records a kernel's run into an MCAP file (relact run --record, docs/viewer.md): listens to its
// fact changes and log, samples the robot and the objects at up to 100 Hz after each tick, and
// records the trajectory files activities write into the output folder.
#include <memory>
#include <string>

#include "record/RunRecorder.h"

namespace relact::internal {

class Kernel;

class KernelRecorder {
 public:
  /// Attach before kernel.load() so that the facts of the scenario are recorded too. The file is
  /// created now (InputError when it cannot be). outputDir is where activities write files.
  KernelRecorder(Kernel& kernel, const std::string& path, const std::string& outputDir);
  ~KernelRecorder();
  KernelRecorder(const KernelRecorder&) = delete;
  KernelRecorder& operator=(const KernelRecorder&) = delete;

  /// Streams every message as it is written (relact view --live). Call before the run.
  void setTap(RunRecorder::Tap tap, RunRecorder::AttachmentTap attachments);
  /// Records a last sample and closes the file; the kernel may go on, unrecorded.
  void finish();
  const std::string& path() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;  ///< shared with the kernel's listeners, which may outlive this
};

}  // namespace relact::internal

#include "input/sample_copy.h"

#include <QFileInfo>

#include "batch.h"

namespace rinscal::app {
namespace {
bool has_suffix(const std::string& filename, const char* suffix) {
  return QFileInfo(QString::fromStdString(filename)).suffix().toLower() == QLatin1String(suffix);
}
}  // namespace

SampleCopy::SampleCopy(const Options& o, const LogHeader& header) {
  if (o.isSet("save-gimbal-log")) {
    if (!header.has_gimbal) throw Failure{kBadInput, "--save-gimbal-log: the input has no gimbal angles"};
    gimbal_.emplace(o.text("save-gimbal-log"));
  }
  if (!o.isSet("save-log")) return;
  const std::string filename = o.text("save-log");
  if (has_suffix(filename, "csv"))
    csv_.emplace(filename, header);
  else if (has_suffix(filename, "imr"))
    imr_.emplace(filename, header);
  else
    native_.emplace(filename, header);
}

void SampleCopy::append(const ImuSample& s) {
  if (csv_) csv_->append(s);
  if (imr_) imr_->append(s);
  if (native_) native_->append(s);
  if (gimbal_) gimbal_->append(s);
}

void SampleCopy::close() {
  if (csv_) csv_->close();
  if (imr_) imr_->close();
  if (native_) native_->close();
  if (gimbal_) gimbal_->close();
}

}  // namespace rinscal::app

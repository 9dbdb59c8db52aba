#include "rinscal/io/log/gimbal_log.h"

#include "../decimal.h"
#include "file_output.h"
#include "rinscal/math/units.h"

namespace rinscal {

GimbalLogWriter::GimbalLogWriter(const std::string& filename)
    : filename_(filename), file_(detail::create_file(filename)), buffer_("t_s,outer_deg,inner_deg\n") {}

GimbalLogWriter::~GimbalLogWriter() { detail::close_file_quietly(file_, buffer_); }

void GimbalLogWriter::append(const ImuSample& s) {
  if (!file_) throw LogError(filename_ + ": append after close");
  if (!s.has_gimbal())
    throw LogError(filename_ + ": sample at t = " + detail::shortest(s.t_s) +
                   " has no gimbal angles to write");
  buffer_ += detail::shortest(s.t_s) + ',' + detail::user_decimal(s.outer_rad, units::to_deg, units::deg) +
             ',' + detail::user_decimal(s.inner_rad, units::to_deg, units::deg) + '\n';
  detail::write_when_full(file_, buffer_, filename_);
}

void GimbalLogWriter::close() { detail::close_file(file_, buffer_, filename_); }

}  // namespace rinscal

#pragma once
// The start of a log to import, for the import dialog (no widgets): its first
// lines as text, and its first samples read through core's LogReader with the
// profile being edited. Both read only the beginning of the file, so a
// 30-minute 1000 Hz log costs no more than a short one, and the dialog can
// try every change of the form at once.

#include <QString>
#include <QStringList>
#include <cstddef>
#include <vector>

#include "rinscal/io/log/imu_log.h"

namespace rinscal::ui {

struct FileHead {
  QStringList lines;       // the first lines, without their terminators
  bool truncated = false;  // the file goes on after them
  QString error;           // why the file cannot be read; empty when it was
};
// At most maxLines lines and maxBytes bytes; a line over 400 characters is cut ("...").
FileHead readFileHead(const QString& fileName, int maxLines = 200, qint64 maxBytes = 256 * 1024);

struct ImportPreview {
  LogHeader header;
  std::vector<ImuSample> samples;  // the first samples, increments in I (rad, m/s)
  bool wholeLog = false;           // the log ended within the preview
  QString error;                   // the reader's message ("FILE:LINE: column N: why"); empty when read
};
// Samples up to `seconds` after the first one, at most maxSamples. On a bad
// line the blocks read before it are kept, so the plot shows what was read.
ImportPreview previewImport(const QString& logFile, const LogImport& import, double seconds,
                            std::size_t maxSamples);

// The line of `fileName` that a reader's message points at, by LogError's
// contract ("FILE:LINE: ..."); 0 when the message names no line of that file.
int errorLine(const QString& message, const QString& fileName);

}  // namespace rinscal::ui

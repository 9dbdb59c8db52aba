#pragma once
// The font of the views that line up columns (a log's raw lines, the numbers
// of the results and the archive, the path's attitude letters): one that Qt
// confirms is fixed pitch. What the platform names as its fixed font need not
// be: the offscreen platform answers the proportional application font, and
// fontconfig's "monospace" may be a family without the spacing flag (Noto
// Sans Mono CJK), which Qt takes for proportional.

#include <QFont>

namespace rinscal::ui {

// The system's fixed font when QFontInfo confirms it fixed pitch; else, at
// its size, the first family that QFontInfo confirms: the known monospace
// families, then any the font database calls fixed pitch. The system's fixed
// font when the machine has none.
QFont fixedPitchFont();

}  // namespace rinscal::ui

#pragma once
// What went wrong in the user's words first, the core's exact message after
// it (docs/editor.md, "Errors"): "This is not a Fur Studio preset (unknown
// key 'hello')." over "bad.json: /hello: unknown key 'hello' (allowed: ...)".
// The core's messages name the file, the place and the reason
// (fur/base/error.hpp); this reads which kind of failure it was from them.
#include <QString>

namespace furstudio {

// The sentence that leads an error opening or checking a preset file, from
// the core's message (`detail`); a general one where the kind is not known.
QString plainPresetProblem(const QString& detail);

// The sentence, a blank line and "Details: " with the core's message.
QString inPlainWords(const QString& sentence, const QString& detail);

} // namespace furstudio

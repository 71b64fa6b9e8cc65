#pragma once
// A closed interval of allowed values: the preset's limits, checked by the
// JSON reader and shown by the editor's controls.

namespace fur {

struct Range {
    double min;
    double max;
};

} // namespace fur

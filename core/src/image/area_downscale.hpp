#pragma once
// Downscaling by area averaging, fed one band of source rows at a time.

#include <fur/image/image.hpp>

#include <cstdint>
#include <vector>

namespace fur {

// Each target pixel is the mean of the source area it covers; a source pixel
// that straddles two target pixels is split between them by the part lying
// in each (a box filter as wide as the reduction: no negative lobes, so a
// mask or a colour never rings outside its source values, and the mean is
// kept). The weights are exact integers. Rows arrive in order in bands of any
// height, and besides the target only two target rows of sums are held, so a
// load's memory follows the texture it makes, not the file's claimed size.
// `image` area-downscaled to `width` (the height in proportion, at least 1),
// or as it is when it is no wider; marked high dynamic range when scaled
// (its averages are no longer k/255).
Image downscaledToWidth(const Image& image, int width);

class AreaDownscale {
public:
    // targetWidth <= sourceWidth and targetHeight <= sourceHeight, all >= 1.
    AreaDownscale(int sourceWidth, int sourceHeight, int channels, int targetWidth, int targetHeight);

    // The next `rows` source rows, `channels` floats a pixel, rows contiguous.
    void addRows(const float* pixels, int rows);
    // The target, once every source row has been added.
    Image finish();

private:
    // Where source pixel i lands: `first` units of it on target pixel
    // `target`, `second` on target + 1; a source pixel is `targetCount` units
    // and a target pixel `sourceCount`.
    struct Cover {
        int target = 0;
        std::int64_t first = 0;
        std::int64_t second = 0;
    };
    static std::vector<Cover> covers(int sourceCount, int targetCount);
    void addRow(const float* row);
    void emitCurrentRow();

    int m_sourceHeight;
    int m_channels;
    int m_targetWidth;
    std::vector<Cover> m_columns;
    std::vector<Cover> m_rows;
    std::vector<double> m_across;  // one source row summed into target columns
    std::vector<double> m_current; // weighted sums of target row m_currentRow
    std::vector<double> m_next;    // ... and of the row below it
    double m_norm;                 // a target pixel's total weight
    int m_sourceRow = 0;
    int m_currentRow = 0;
    Image m_target;
};

} // namespace fur

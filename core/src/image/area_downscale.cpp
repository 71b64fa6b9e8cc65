#include "image/area_downscale.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace fur {

Image downscaledToWidth(const Image& image, int width)
{
    if (image.width <= width)
        return image;
    const int height = std::max(1, int(std::lround(double(image.height) * width / image.width)));
    AreaDownscale downscale(image.width, image.height, image.channels, width, height);
    downscale.addRows(image.pixels.data(), image.height);
    Image out = downscale.finish();
    out.highDynamicRange = true;
    return out;
}

AreaDownscale::AreaDownscale(int sourceWidth, int sourceHeight, int channels, int targetWidth,
                             int targetHeight)
    : m_sourceHeight(sourceHeight), m_channels(channels), m_targetWidth(targetWidth),
      m_columns(covers(sourceWidth, targetWidth)), m_rows(covers(sourceHeight, targetHeight)),
      m_across(std::size_t(targetWidth) * channels), m_current(m_across.size()), m_next(m_across.size()),
      m_norm(double(sourceWidth) * double(sourceHeight)), m_target(targetWidth, targetHeight, channels)
{
}

std::vector<AreaDownscale::Cover> AreaDownscale::covers(int sourceCount, int targetCount)
{
    if (targetCount < 1 || targetCount > sourceCount)
        throw Error("area downscale from " + std::to_string(sourceCount) + " to " +
                    std::to_string(targetCount) + " pixels: the target must have 1 to " +
                    std::to_string(sourceCount));
    // In units of 1 / (sourceCount * targetCount) of the extent: source pixel
    // i spans [i * targetCount, (i + 1) * targetCount), target pixel j spans
    // [j * sourceCount, (j + 1) * sourceCount). A source pixel is no wider
    // than a target pixel, so it meets at most two.
    std::vector<Cover> result(static_cast<std::size_t>(sourceCount));
    for (int i = 0; i < sourceCount; ++i) {
        const std::int64_t begin = std::int64_t(i) * targetCount;
        const std::int64_t end = begin + targetCount;
        const int j = int(begin / sourceCount);
        const std::int64_t boundary = std::int64_t(j + 1) * sourceCount;
        result[std::size_t(i)] =
            end <= boundary ? Cover{j, targetCount, 0} : Cover{j, boundary - begin, end - boundary};
    }
    return result;
}

void AreaDownscale::addRows(const float* pixels, int rows)
{
    const std::size_t rowValues = m_columns.size() * std::size_t(m_channels);
    for (int r = 0; r < rows; ++r)
        addRow(pixels + std::size_t(r) * rowValues);
}

void AreaDownscale::addRow(const float* row)
{
    if (m_sourceRow >= m_sourceHeight)
        throw Error("area downscale: more than the " + std::to_string(m_sourceHeight) + " source rows");
    std::fill(m_across.begin(), m_across.end(), 0.0);
    const int c = m_channels;
    for (std::size_t i = 0; i < m_columns.size(); ++i) {
        const Cover& cover = m_columns[i];
        double* first = m_across.data() + std::size_t(cover.target) * c;
        const float* source = row + i * c;
        for (int k = 0; k < c; ++k)
            first[k] += double(cover.first) * source[k];
        if (cover.second > 0)
            for (int k = 0; k < c; ++k)
                first[c + k] += double(cover.second) * source[k];
    }

    const Cover& cover = m_rows[std::size_t(m_sourceRow)];
    if (cover.target != m_currentRow) // rows are in order: the current target row is complete
        emitCurrentRow();
    for (std::size_t v = 0; v < m_across.size(); ++v)
        m_current[v] += double(cover.first) * m_across[v];
    if (cover.second > 0)
        for (std::size_t v = 0; v < m_across.size(); ++v)
            m_next[v] += double(cover.second) * m_across[v];
    ++m_sourceRow;
}

void AreaDownscale::emitCurrentRow()
{
    float* out = m_target.pixels.data() + std::size_t(m_currentRow) * m_targetWidth * m_channels;
    for (std::size_t v = 0; v < m_current.size(); ++v)
        out[v] = float(m_current[v] / m_norm);
    m_current.swap(m_next);
    std::fill(m_next.begin(), m_next.end(), 0.0);
    ++m_currentRow;
}

Image AreaDownscale::finish()
{
    if (m_sourceRow != m_sourceHeight)
        throw Error("area downscale: " + std::to_string(m_sourceRow) + " of " +
                    std::to_string(m_sourceHeight) + " source rows added");
    if (m_currentRow < m_target.height)
        emitCurrentRow(); // the last source row ends exactly on the last target row's edge
    return std::move(m_target);
}

} // namespace fur

#include "editor_fixture.hpp"

#include "viewport.hpp"

#include <QAction>
#include <QByteArray>
#include <QFile>
#include <QTest>
#include <QUndoStack>
#include <cstring>
#include <limits>
#include <vector>

void checkUndoableChange(EditorFixture& f, const std::function<void()>& change,
                         const std::function<bool(const fur::Preset&)>& changed)
{
    QUndoStack& undo = *f.document().undoStack();
    const fur::Preset before = f.document().preset();
    const QImage beforeImage = f.frame();
    const int steps = undo.index(); // count() keeps undone steps until the next push
    const bool wasModified = f.document().isModified();
    change();
    QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
    QCOMPARE(undo.index(), steps + 1);
    QVERIFY(changed(f.document().preset()));
    QVERIFY(f.document().isModified());
    const fur::Preset after = f.document().preset();
    const QImage afterImage = f.frame();
    QVERIFY2(afterImage != beforeImage, "the image must change");
    undo.undo();
    QVERIFY(f.document().preset() == before);
    QCOMPARE(f.frame(), beforeImage);
    QCOMPARE(f.document().isModified(), wasModified);
    undo.redo();
    QVERIFY(f.document().preset() == after);
    QCOMPARE(f.frame(), afterImage);
}

bool EditorFixture::open()
{
    m_window.reset();
    m_prompter = ScriptedPrompter();
    m_dir = std::make_unique<QTemporaryDir>();
    furstudio::MainWindow::Options options;
    options.recoveryFolder = path("recovery");
    options.userPresetFolder = path("presets");
    options.autosaveSeconds = 3600; // tests call autosaveNow() themselves
    m_window = std::make_unique<furstudio::MainWindow>(m_prompter, options);
    // Every frame full: a frame the tests compare must not depend on how
    // long the last one took on a busy machine (ViewportTest tests the
    // lighter frames with a limit of its own).
    m_window->viewport()->setInteractiveFrameLimit(std::numeric_limits<double>::infinity());
    m_window->resize(1200, 800);
    m_window->show();
    if (!QTest::qWaitForWindowExposed(m_window.get()))
        return false;
    return QTest::qWaitFor([this] { return m_window->viewport()->framesRendered() > 0; }, 30000);
}

void EditorFixture::freeze()
{
    m_window->action("animate")->setChecked(false);
    m_window->action("turntable")->setChecked(false);
    m_window->viewport()->setTimeSeconds(0.0);
}

std::unique_ptr<furstudio::MainWindow> EditorFixture::windowAfterCrash(ScriptedPrompter& prompter)
{
    furstudio::MainWindow::Options options;
    options.recoveryFolder = path("recovery");
    options.userPresetFolder = path("presets");
    auto window = std::make_unique<furstudio::MainWindow>(prompter, options);
    window->viewport()->setInteractiveFrameLimit(std::numeric_limits<double>::infinity());
    window->controller().offerRecovery();
    return window;
}

void EditorFixture::close()
{
    m_window.reset();
}

QImage EditorFixture::frame()
{
    return m_window->viewport()->grabFramebuffer().convertToFormat(QImage::Format_RGBA8888);
}

namespace {
// The pixels that differ from `background` by more than 8 levels in a channel.
struct FurPixels {
    long long count = 0;
    long long total = 0;
    double sum[3] = {0, 0, 0};
};

FurPixels furPixels(const QImage& image, const QColor& background)
{
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
    FurPixels fur;
    fur.total = (long long)rgba.width() * rgba.height();
    for (int y = 0; y < rgba.height(); ++y) {
        const uchar* row = rgba.constScanLine(y);
        for (int x = 0; x < rgba.width(); ++x) {
            const uchar* p = row + 4 * x;
            if (std::abs(p[0] - background.red()) > 8 || std::abs(p[1] - background.green()) > 8 ||
                std::abs(p[2] - background.blue()) > 8) {
                for (int c = 0; c < 3; ++c)
                    fur.sum[c] += p[c];
                ++fur.count;
            }
        }
    }
    return fur;
}
} // namespace

double coverage(const QImage& image, const QColor& background)
{
    const FurPixels fur = furPixels(image, background);
    return double(fur.count) / double(fur.total);
}

QColor meanFurColour(const QImage& image, const QColor& background)
{
    const FurPixels fur = furPixels(image, background);
    if (fur.count == 0)
        return {};
    return QColor(int(fur.sum[0] / fur.count), int(fur.sum[1] / fur.count), int(fur.sum[2] / fur.count));
}

void writeSquareGltf(const QString& path, const glm::dvec3& centre, double halfSize)
{
    std::vector<float> positions, normals, uvs;
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        positions.insert(positions.end(), {float(centre.x + c[0] * halfSize),
                                           float(centre.y + c[1] * halfSize), float(centre.z)});
        normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
        uvs.insert(uvs.end(), {(c[0] + 1) * 0.5f, (c[1] + 1) * 0.5f});
    }
    const std::vector<std::uint16_t> indices{0, 1, 2, 0, 2, 3};
    QByteArray buffer;
    auto append = [&buffer](const void* data, std::size_t bytes) {
        buffer.append(static_cast<const char*>(data), qsizetype(bytes));
    };
    append(positions.data(), positions.size() * 4); // 48 bytes at 0
    append(normals.data(), normals.size() * 4);     // 48 at 48
    append(uvs.data(), uvs.size() * 4);             // 32 at 96
    append(indices.data(), indices.size() * 2);     // 12 at 128
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        lo[a] = positions[std::size_t(a)];
        hi[a] = positions[std::size_t(a)];
        for (std::size_t i = std::size_t(a); i < positions.size(); i += 3) {
            lo[a] = std::min(lo[a], positions[i]);
            hi[a] = std::max(hi[a], positions[i]);
        }
    }
    const QString json =
        QStringLiteral(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3}]}],
"buffers":[{"byteLength":%1,"uri":"data:application/octet-stream;base64,%2"}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
{"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[%3,%4,%5],"max":[%6,%7,%8]},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
{"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"}]})")
            .arg(buffer.size())
            .arg(QString::fromLatin1(buffer.toBase64()))
            .arg(double(lo[0]), 0, 'g', 9)
            .arg(double(lo[1]), 0, 'g', 9)
            .arg(double(lo[2]), 0, 'g', 9)
            .arg(double(hi[0]), 0, 'g', 9)
            .arg(double(hi[1]), 0, 'g', 9)
            .arg(double(hi[2]), 0, 'g', 9);
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(json.toUtf8());
}

fur::Image toImage(const QImage& q)
{
    const QImage rgba = q.convertToFormat(QImage::Format_RGBA8888);
    fur::Image image(rgba.width(), rgba.height(), 4);
    for (int y = 0; y < rgba.height(); ++y)
        for (int x = 0; x < rgba.width(); ++x) {
            const QRgb p = rgba.pixel(x, y);
            image.at(x, y, 0) = float(qRed(p) / 255.0);
            image.at(x, y, 1) = float(qGreen(p) / 255.0);
            image.at(x, y, 2) = float(qBlue(p) / 255.0);
            image.at(x, y, 3) = 1.0f;
        }
    return image;
}

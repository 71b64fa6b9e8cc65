// Runs every editor test class in one QApplication (one X connection, one
// GL driver load). Settings and standard paths are isolated test ones.
#include "viewport.hpp"

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>

int runViewportTests(int argc, char** argv);
int runControlTests(int argc, char** argv);
int runFileTests(int argc, char** argv);
int runLightingTests(int argc, char** argv);
int runSceneTests(int argc, char** argv);
int runPaintTests(int argc, char** argv);
int runSceneFileTests(int argc, char** argv);
int runGltfFileTests(int argc, char** argv);

int main(int argc, char** argv)
{
    furstudio::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setOrganizationName("FurStudioTests");
    QApplication::setApplicationName("furstudio_editor_tests");
    QSettings().clear();
    int failures = 0;
    failures += runViewportTests(argc, argv);
    failures += runControlTests(argc, argv);
    failures += runFileTests(argc, argv);
    failures += runLightingTests(argc, argv);
    failures += runSceneTests(argc, argv);
    failures += runPaintTests(argc, argv);
    failures += runSceneFileTests(argc, argv);
    failures += runGltfFileTests(argc, argv);
    return failures == 0 ? 0 : 1;
}

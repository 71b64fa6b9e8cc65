// glTF in the editor (docs/gltf-extension.md): Export glTF writes what the
// viewport shows, and a mesh imported with its fur opens to the same frame.
#include "editor_fixture.hpp"

#include "outline_panel.hpp"
#include "scene_bar.hpp"
#include "viewport.hpp"

#include <furtest/test_meshes.hpp>

#include <fur/exchange/gltf_fur.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/mesh/gltf_import.hpp>

#include <QAction>
#include <QTest>

class GltfFileTest : public QObject {
    Q_OBJECT
    EditorFixture f;

    furstudio::Viewport& viewport() { return *f.window().viewport(); }

private slots:
    void init()
    {
        QVERIFY(f.open());
        f.freeze();
    }
    void cleanup() { f.close(); }

    void theExportHoldsThePresetThePartsAndTheScaleShown()
    {
        // A character on its platform: the body furred, the platform bare
        // (the default), at a fur scale of the user's.
        furtest::CylinderOptions withPlatform;
        withPlatform.platform = true;
        withPlatform.strict = true;
        const QString stand = f.path("stand.gltf");
        furtest::writeBendingCylinder(stand.toStdString(), withPlatform);
        QVERIFY(f.window().controller().newFromBuiltin("cow"));
        QVERIFY(f.window().importMesh(stand));
        f.window().sceneBar()->setFurScale({fur::FurScale::Mode::Value, 0.004});
        QCOMPARE(viewport().bareParts(), std::vector<std::uint32_t>{1});

        const QString glb = f.path("stand");
        QVERIFY(f.window().exportGltf(glb)); // ".glb" added
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        const fur::ImportedMesh back = fur::importGltf((glb + ".glb").toStdString());
        const std::optional<fur::EmbeddedFur> fur = fur::readEmbeddedFur(back.mesh, "stand.glb");
        QVERIFY(fur.has_value());
        // The preset but for its generated slots, baked into the file's images.
        fur::Preset exported = fur->preset;
        QCOMPARE(exported.textures.diffuse.kind, fur::TextureSlot::Kind::File);
        QCOMPARE(exported.textures.alpha.kind, fur::TextureSlot::Kind::File);
        exported.textures.diffuse = f.document().preset().textures.diffuse;
        exported.textures.alpha = f.document().preset().textures.alpha;
        QCOMPARE(exported, f.document().preset());
        QCOMPARE(fur->furScale, 0.004);
        QCOMPARE(fur->bareParts, std::vector<std::uint32_t>{1});
        QCOMPARE(back.rig.clips.size(), std::size_t(3));
    }

    void aMeshWithFurOpensItsFurAtItsScaleToTheSameFrame()
    {
        QVERIFY(f.window().controller().newFromBuiltin("moss"));
        QVERIFY(f.window().importMesh("sphere"));
        const QImage before = f.frame();
        const QString glb = f.path("moss.glb");
        QVERIFY(f.window().exportGltf(glb));

        // Another preset and mesh, then the .glb: its fur, untitled, on its mesh.
        QVERIFY(f.window().controller().newFromBuiltin("leopard"));
        QVERIFY(f.window().importMesh("box"));
        QVERIFY(f.window().importMesh(glb));
        QVERIFY2(f.prompter().errors.isEmpty(), qPrintable(f.prompter().errors.join('\n')));
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Moss"));
        QVERIFY(f.document().path().isEmpty());
        QCOMPARE(viewport().furScaleSetting().mode, fur::FurScale::Mode::Value);
        QCOMPARE(viewport().furScale(), 1.0);
        // The sphere exported in its own coordinates keeps its up (+Z): the
        // orbit camera, the stage and the wind see the same fur.
        QCOMPARE(viewport().mesh().up, glm::vec3(0.0f, 0.0f, 1.0f));
        viewport().frameMesh();
        const QImage after = f.frame();
        QVERIFY(coverage(after, viewport().background()) > 0.05);
        const fur::ImageDifference d = fur::compareImages(toImage(before), toImage(after));
        qInfo("reopened: PSNR %.2f dB against the frame exported", d.psnr);
        QVERIFY2(d.psnr >= 50.0, qPrintable(QString("PSNR %1 dB").arg(d.psnr)));

        // Without its fur: the mesh alone, the document as it was.
        QVERIFY(f.window().controller().newFromBuiltin("cow"));
        QVERIFY(f.window().importMesh(glb, false));
        QCOMPARE(QString::fromStdString(f.document().preset().name), QString("Cow"));
    }
};

int runGltfFileTests(int argc, char** argv)
{
    GltfFileTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "gltf_file_test.moc"

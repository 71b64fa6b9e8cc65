#include <fur/mesh/critter.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <functional>
#include <numbers>

namespace fur {

namespace {

constexpr double kPi = std::numbers::pi;

// The joints, palette entries in this order, each a rig node of the same index.
enum Joint : std::uint16_t {
    Root,
    HipFrontLeft,
    HipFrontRight,
    HipBackLeft,
    HipBackRight,
    Neck,
    Tail,
    kJoints
};

struct JointPlace {
    const char* name;
    int parent;
    glm::dvec3 at; // rest position, world (cm)
};
constexpr double kBackHeight = 30.0; // the body's axis
constexpr JointPlace kJointPlaces[kJoints] = {
    {"Root", -1, {0.0, 0.0, kBackHeight}}, {"Hip.FL", Root, {16.0, 6.0, 26.0}},
    {"Hip.FR", Root, {16.0, -6.0, 26.0}},  {"Hip.BL", Root, {-16.0, 6.0, 26.0}},
    {"Hip.BR", Root, {-16.0, -6.0, 26.0}}, {"Neck", Root, {24.0, 0.0, 33.0}},
    {"Tail", Root, {-26.0, 0.0, 32.0}},
};

// A tube's vertices along a centreline c(s), s in [0, 1], radius r(s), in a
// UV rectangle: u round (0 at `seam`, the direction from the axis where
// the island's edge runs), v along; each vertex skinned by weights(s).
struct TubeSpec {
    std::function<glm::dvec3(double)> centre;
    std::function<double(double)> radius;
    glm::dvec3 seam;     // a direction across the axis: where u = 0 and 1 meet
    glm::dvec2 uvOrigin; // the island's corner in the atlas
    glm::dvec2 uvSize;   // (round, along)
    std::function<std::array<float, kJoints>(double)> weights;
    int rings = 24, segments = 24;
};

void addTube(Mesh& m, const TubeSpec& t)
{
    const auto base = std::uint32_t(m.positions.size());
    for (int j = 0; j <= t.rings; ++j) {
        const double s = double(j) / t.rings;
        const glm::dvec3 c = t.centre(s);
        const double ds = 1e-3;
        const glm::dvec3 axis =
            glm::normalize(t.centre(std::min(s + ds, 1.0)) - t.centre(std::max(s - ds, 0.0)));
        const glm::dvec3 across = glm::normalize(t.seam - axis * glm::dot(t.seam, axis));
        const glm::dvec3 other = glm::cross(axis, across);
        const double r = t.radius(s);
        const std::array<float, kJoints> w = t.weights(s);
        for (int i = 0; i <= t.segments; ++i) {
            const double a = 2.0 * kPi * i / t.segments;
            const glm::dvec3 out = across * std::cos(a) + other * std::sin(a);
            m.positions.emplace_back(c + out * r);
            m.normals.emplace_back(out);
            m.uvs.emplace_back(t.uvOrigin + glm::dvec2(double(i) / t.segments, s) * t.uvSize);
            SkinInfluences influence;
            int k = 0;
            for (int joint = 0; joint < kJoints && k < kMaxInfluences; ++joint)
                if (w[std::size_t(joint)] > 0.0f) {
                    influence.joints[std::size_t(k)] = std::uint16_t(joint);
                    influence.weights[std::size_t(k)] = w[std::size_t(joint)];
                    ++k;
                }
            m.deformation.influences.push_back(influence);
        }
    }
    const std::uint32_t row = std::uint32_t(t.segments + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(t.rings); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(t.segments); ++i) {
            const std::uint32_t a = base + j * row + i, b = a + 1, c = a + row, d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, c, b, d, c}); // counter-clockwise from outside
        }
}

// A closed end's radius: r0 over most of the length, rounded off to 0 at
// an end (s = 0 and/or s = 1) over the last `cap` of it.
double capped(double s, double r0, double capStart, double capEnd)
{
    double r = r0;
    if (capStart > 0.0 && s < capStart)
        r *= std::sqrt(std::max(0.0, 1.0 - std::pow((capStart - s) / capStart, 2.0)));
    if (capEnd > 0.0 && s > 1.0 - capEnd)
        r *= std::sqrt(std::max(0.0, 1.0 - std::pow((s - (1.0 - capEnd)) / capEnd, 2.0)));
    return std::max(r, 1e-3);
}

double smooth(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

std::array<float, kJoints> only(Joint j, float w = 1.0f)
{
    std::array<float, kJoints> a{};
    a[j] = w;
    return a;
}

std::array<float, kJoints> blend(Joint from, Joint to, double f)
{
    std::array<float, kJoints> a{};
    a[from] += float(1.0 - f);
    a[to] += float(f);
    return a;
}

// A LINEAR channel of `node` keyed at 0, 1/8, ..., 1 s (the first and last
// alike: the walk loops) with value(t) at each key.
AnimationChannel keyedChannel(Joint node, AnimatedProperty property, int components,
                              const std::function<std::vector<double>(double)>& value)
{
    constexpr int kKeys = 9;
    AnimationChannel c;
    c.node = node;
    c.property = property;
    c.interpolation = Interpolation::Linear;
    c.components = components;
    for (int k = 0; k < kKeys; ++k) {
        const double t = double(k) / (kKeys - 1);
        c.times.push_back(t);
        const std::vector<double> v = value(t);
        c.values.insert(c.values.end(), v.begin(), v.end());
    }
    return c;
}

// The walk's channels: each hip swings about +Y (the critter's side
// axis), diagonal pairs together; the root bobs; the tail sways; the head nods.
std::vector<AnimationChannel> walkChannels()
{
    const auto swinging = [](Joint node, glm::dvec3 axis, double amplitude, double phase) {
        return keyedChannel(node, AnimatedProperty::Rotation, 4, [=](double t) {
            const glm::dquat q = glm::angleAxis(amplitude * std::sin(2.0 * kPi * t + phase), axis);
            return std::vector<double>{q.x, q.y, q.z, q.w};
        });
    };
    const double swing = 25.0 * kPi / 180.0;
    return {
        swinging(HipFrontLeft, {0, 1, 0}, swing, 0.0),
        swinging(HipBackRight, {0, 1, 0}, swing, 0.0),
        swinging(HipFrontRight, {0, 1, 0}, swing, kPi),
        swinging(HipBackLeft, {0, 1, 0}, swing, kPi),
        swinging(Tail, {0, 0, 1}, 20.0 * kPi / 180.0, 0.5 * kPi),
        swinging(Neck, {0, 1, 0}, 6.0 * kPi / 180.0, 0.0),
        keyedChannel(Root, AnimatedProperty::Translation, 3,
                     [](double t) {
                         const glm::dvec3 at =
                             kJointPlaces[Root].at + glm::dvec3(0.0, 0.0, 0.6 * std::cos(4.0 * kPi * t));
                         return std::vector<double>{at.x, at.y, at.z};
                     }),
    };
}

} // namespace

ImportedMesh makeCritter()
{
    ImportedMesh im;
    Mesh& m = im.mesh;
    m.up = glm::vec3(0.0f, 0.0f, 1.0f);
    m.unitMetres = 0.01;
    m.materials = {{"Coat", {0.55, 0.36, 0.2, 1.0}, -1, std::nullopt},
                   {"Base", {0.32, 0.3, 0.28, 1.0}, -1, std::nullopt}};

    // The body along +X, its seam along the top of its back: 60 cm of
    // surface round and 52 along over a 0.5 x 0.5 island.
    const auto bodyCentre = [](double s) { return glm::dvec3(-26.0 + 52.0 * s, 0.0, kBackHeight); };
    addTube(m, {bodyCentre,
                [](double s) { return capped(s, 9.5, 0.12, 0.12); },
                {0, 0, 1},
                {0.0, 0.0},
                {0.5, 0.5},
                [](double) { return only(Root); },
                32,
                32});
    // Legs: from inside the body down to the base, blended from the root
    // to their hip just below the body; each leg's island of its own size.
    const JointPlace* hips[] = {&kJointPlaces[HipFrontLeft], &kJointPlaces[HipFrontRight],
                                &kJointPlaces[HipBackLeft], &kJointPlaces[HipBackRight]};
    const glm::dvec2 legUv[] = {{0.5, 0.0}, {0.75, 0.0}, {0.5, 0.5}, {0.625, 0.5}};
    const glm::dvec2 legUvSize[] = {{0.25, 0.5}, {0.25, 0.5}, {0.125, 0.25}, {0.125, 0.25}};
    for (int leg = 0; leg < 4; ++leg) {
        const glm::dvec3 top = hips[leg]->at + glm::dvec3(0.0, 0.0, 4.0);
        const Joint hip = Joint(HipFrontLeft + leg);
        addTube(m, {[top](double s) { return top + glm::dvec3(0.0, 0.0, -30.0 * s); },
                    [](double s) { return capped(s, 3.4 - 1.0 * s, 0.0, 0.06); },
                    {1, 0, 0},
                    legUv[leg],
                    legUvSize[leg],
                    [hip](double s) { return blend(Root, hip, smooth(0.02, 0.2, s)); },
                    20,
                    16});
    }
    // The head: a tube forward and up from the neck, its snout tapering.
    const glm::dvec3 neck = kJointPlaces[Neck].at;
    addTube(m, {[neck](double s) {
                    return neck + glm::dvec3(-4.0 + 20.0 * s, 0.0, 6.0 * std::sin(s * kPi * 0.7));
                },
                [](double s) { return capped(s, 6.5 * (1.0 - 0.45 * s), 0.15, 0.12); },
                {0, 0, 1},
                {0.75, 0.5},
                {0.25, 0.25},
                [](double s) { return blend(Root, Neck, smooth(0.0, 0.3, s)); },
                20,
                24});
    // The tail: back and up from the rump, thinning to a tip.
    const glm::dvec3 tail = kJointPlaces[Tail].at;
    addTube(m, {[tail](double s) { return tail + glm::dvec3(-22.0 * s, 0.0, 10.0 * s * s); },
                [](double s) { return capped(s, 3.0 * (1.0 - 0.6 * s), 0.0, 0.1); },
                {0, 0, 1},
                {0.5, 0.75},
                {0.5, 0.25},
                [](double s) { return blend(Root, Tail, smooth(0.0, 0.25, s)); },
                20,
                16});
    const std::uint32_t bodyIndices = std::uint32_t(m.indices.size());
    // Smooth normals over the tubes (their caps too), before the base's
    // hard edges join the mesh.
    generateNormals(m);

    // The display base: an unskinned disc 1 cm thick just under the feet.
    const auto baseFirst = std::uint32_t(m.positions.size());
    constexpr int kRim = 48;
    for (const double z : {-0.5, -1.5})
        for (int i = 0; i < kRim; ++i) {
            const double a = 2.0 * kPi * i / kRim;
            m.positions.emplace_back(glm::dvec3(40.0 * std::cos(a), 26.0 * std::sin(a), z));
            m.normals.emplace_back(z > -1.0 ? glm::vec3(0, 0, 1) : glm::vec3(0, 0, -1));
            m.uvs.emplace_back(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
            m.deformation.influences.push_back({});
        }
    for (int i = 1; i + 1 < kRim; ++i) {
        m.indices.insert(m.indices.end(),
                         {baseFirst, baseFirst + std::uint32_t(i), baseFirst + std::uint32_t(i + 1)});
        const std::uint32_t b = baseFirst + kRim;
        m.indices.insert(m.indices.end(), {b, b + std::uint32_t(i + 1), b + std::uint32_t(i)});
    }
    // Its rim: a band of its own vertices, facing out.
    const auto rimFirst = std::uint32_t(m.positions.size());
    for (int i = 0; i <= kRim; ++i) {
        const double a = 2.0 * kPi * i / kRim;
        const glm::dvec3 out = glm::normalize(glm::dvec3(std::cos(a) / 40.0, std::sin(a) / 26.0, 0.0));
        for (const double z : {-0.5, -1.5}) {
            m.positions.emplace_back(glm::dvec3(40.0 * std::cos(a), 26.0 * std::sin(a), z));
            m.normals.emplace_back(out);
            m.uvs.emplace_back(double(i) / kRim, z > -1.0 ? 0.0 : 1.0);
            m.deformation.influences.push_back({});
        }
    }
    for (std::uint32_t i = 0; i < std::uint32_t(kRim); ++i) {
        const std::uint32_t a = rimFirst + 2 * i, b = a + 1, c = a + 2, d = a + 3;
        m.indices.insert(m.indices.end(), {a, b, c, c, b, d});
    }
    m.parts = {{0, bodyIndices, 0, "Critter", "CritterBody"},
               {bodyIndices, std::uint32_t(m.indices.size()) - bodyIndices, 1, "Base", "BaseDisc"}};
    m.deformation.paletteSize = kJoints;

    // The rig: the joints at their rest places (each node relative to its
    // parent), inverse binds undoing them, the walk.
    Rig& rig = im.rig;
    for (const JointPlace& j : kJointPlaces) {
        RigNode node;
        node.name = j.name;
        node.parent = j.parent;
        node.translation = j.parent < 0 ? j.at : j.at - kJointPlaces[j.parent].at;
        rig.nodes.push_back(node);
        rig.palette.push_back({int(rig.nodes.size()) - 1, glm::translate(glm::dmat4(1.0), -j.at)});
    }
    AnimationClip walk;
    walk.name = "Walk";
    walk.duration = 1.0;
    walk.channels = walkChannels();
    rig.clips.push_back(walk);

    im.parts = {{"Critter", "CritterBody", {"Coat"}, 0, 0}, {"Base", "BaseDisc", {"Base"}, 0, -1}};
    im.skins = {{"CritterSkin", kJoints}};
    im.attributes = {"POSITION", "NORMAL", "TEXCOORD_0", "JOINTS_0", "WEIGHTS_0"};
    im.primitiveCount = 2;
    validateMesh(m, "critter");
    return im;
}

} // namespace fur

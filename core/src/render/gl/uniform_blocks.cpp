#include "uniform_blocks.hpp"

#include <cstring>

namespace fur::gl {

namespace {

#define FUR_MEMBER(block, name, member)                                                                      \
    {                                                                                                        \
        name, offsetof(block, member), 0                                                                     \
    }
#define FUR_ARRAY(block, name, member)                                                                       \
    {                                                                                                        \
        name, offsetof(block, member), sizeof(block::member[0])                                              \
    }

constexpr BlockMember kFrameMembers[] = {
    FUR_MEMBER(FrameBlock, "uModelViewProjection", modelViewProjection),
    FUR_MEMBER(FrameBlock, "uModelLinear", modelLinear),
    FUR_MEMBER(FrameBlock, "uNormalMatrix", normalMatrix),
    FUR_MEMBER(FrameBlock, "uEyeFromOrigin", eyeFromOrigin),
    FUR_MEMBER(FrameBlock, "uMeshToFur", meshToFur),
    FUR_ARRAY(FrameBlock, "uAmbientSH[0]", ambientSH),
    FUR_ARRAY(FrameBlock, "uLightDirection[0]", lightDirection),
    FUR_ARRAY(FrameBlock, "uLightRadiance[0]", lightRadiance),
    FUR_MEMBER(FrameBlock, "uBend", bend),
    FUR_MEMBER(FrameBlock, "uPhase", phase),
    FUR_MEMBER(FrameBlock, "uGravity", gravity),
    FUR_MEMBER(FrameBlock, "uWaveScale", waveScale),
    FUR_MEMBER(FrameBlock, "uViewportHalf", viewportHalf),
    FUR_ARRAY(FrameBlock, "uShadowFromWorld[0]", shadowFromWorld),
    FUR_ARRAY(FrameBlock, "uShadowMap[0]", shadowMap),
    FUR_ARRAY(FrameBlock, "uFurShadow[0]", furShadow),
};

constexpr BlockMember kMaterialMembers[] = {
    FUR_MEMBER(MaterialBlock, "uUvScale", uvScale),
    FUR_MEMBER(MaterialBlock, "uUvOffset", uvOffset),
    FUR_MEMBER(MaterialBlock, "uMeshUvScale", meshUvScale),
    FUR_MEMBER(MaterialBlock, "uMeshUvOffset", meshUvOffset),
    FUR_MEMBER(MaterialBlock, "uTaper", taper),
    FUR_MEMBER(MaterialBlock, "uCurl", curl),
    FUR_MEMBER(MaterialBlock, "uRimColour", rimColour),
    FUR_MEMBER(MaterialBlock, "uRimPower", rimPower),
    FUR_MEMBER(MaterialBlock, "uPrimaryColour", primaryColour),
    FUR_MEMBER(MaterialBlock, "uPrimaryExponent", primaryExponent),
    FUR_MEMBER(MaterialBlock, "uSecondaryColour", secondaryColour),
    FUR_MEMBER(MaterialBlock, "uSecondaryExponent", secondaryExponent),
    FUR_MEMBER(MaterialBlock, "uRampCount", rampCount),
    FUR_MEMBER(MaterialBlock, "uRampMode", rampMode),
    FUR_MEMBER(MaterialBlock, "uMaskSeed", maskSeed),
    FUR_MEMBER(MaterialBlock, "uFootprintFilter", footprintFilter),
    FUR_MEMBER(MaterialBlock, "uLengthScale", lengthScale),
    FUR_MEMBER(MaterialBlock, "uStiffness", stiffness),
    FUR_MEMBER(MaterialBlock, "uMotionScale", motionScale),
    FUR_MEMBER(MaterialBlock, "uMotionMaxBend", motionMaxBend),
    FUR_MEMBER(MaterialBlock, "uGroomAngle", groomAngle),
    FUR_MEMBER(MaterialBlock, "uGroomProfile", groomProfile),
    FUR_MEMBER(MaterialBlock, "uGravityStrength", gravityStrength),
    FUR_MEMBER(MaterialBlock, "uStrandDensity", strandDensity),
    FUR_MEMBER(MaterialBlock, "uLengthVariation", lengthVariation),
    FUR_MEMBER(MaterialBlock, "uClumping", clumping),
    FUR_MEMBER(MaterialBlock, "uClumps", clumps),
    FUR_MEMBER(MaterialBlock, "uOcclusionCurve", occlusionCurve),
    FUR_MEMBER(MaterialBlock, "uNormalBlend", normalBlend),
    FUR_MEMBER(MaterialBlock, "uWrap", wrap),
    FUR_MEMBER(MaterialBlock, "uPrimaryShift", primaryShift),
    FUR_MEMBER(MaterialBlock, "uSecondaryShift", secondaryShift),
    FUR_MEMBER(MaterialBlock, "uRimFocus", rimFocus),
    FUR_MEMBER(MaterialBlock, "uMaskScale", maskScale),
    FUR_MEMBER(MaterialBlock, "uFinStrength", finStrength),
    FUR_MEMBER(MaterialBlock, "uFinFade", finFade),
    FUR_MEMBER(MaterialBlock, "uAuthoredSpacing", authoredSpacing),
    FUR_MEMBER(MaterialBlock, "uSpanFilter", spanFilter),
    FUR_MEMBER(MaterialBlock, "uTileScale", tileScale),
    FUR_MEMBER(MaterialBlock, "uClumpSeed", clumpSeed),
    FUR_MEMBER(MaterialBlock, "uTriplanarSharpness", triplanarSharpness),
    FUR_MEMBER(MaterialBlock, "uSelfShadow", selfShadow),
    FUR_MEMBER(MaterialBlock, "uSelfShadowDensity", selfShadowDensity),
    FUR_ARRAY(MaterialBlock, "uRampPosition[0]", rampPosition),
    FUR_ARRAY(MaterialBlock, "uRampColour[0]", rampColour),
};

constexpr BlockMember kPassMembers[] = {
    FUR_MEMBER(PassBlock, "uShellSpacing", shellSpacing),
    FUR_MEMBER(PassBlock, "uShellCount", shellCount),
    FUR_MEMBER(PassBlock, "uFirstShell", firstShell),
    FUR_MEMBER(PassBlock, "uAuthored", authored),
    FUR_MEMBER(PassBlock, "uOpacityExponent", opacityExponent),
    FUR_MEMBER(PassBlock, "uOcclusion", occlusion),
    FUR_MEMBER(PassBlock, "uFinTipFirst", finTipFirst),
    FUR_MEMBER(PassBlock, "uPaletteSize", paletteSize),
    FUR_MEMBER(PassBlock, "uMorphWeightCount", morphWeightCount),
    FUR_MEMBER(PassBlock, "uShadowLight", shadowLight),
};

#undef FUR_MEMBER
#undef FUR_ARRAY

} // namespace

std::span<const BlockMember> frameBlockMembers()
{
    return kFrameMembers;
}

std::span<const BlockMember> materialBlockMembers()
{
    return kMaterialMembers;
}

std::span<const BlockMember> passBlockMembers()
{
    return kPassMembers;
}

void UniformBlockBuffers::bind(Cached& cached, GLuint binding, const void* data, std::size_t size)
{
    if (!cached.buffer) {
        cached.buffer = createBuffer();
        glBindBuffer(GL_UNIFORM_BUFFER, cached.buffer.id());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(size), data, GL_DYNAMIC_DRAW);
        std::memcpy(cached.bytes, data, size);
        cached.size = size;
        m_bytesWritten += size;
    } else if (std::memcmp(cached.bytes, data, size) != 0) {
        glBindBuffer(GL_UNIFORM_BUFFER, cached.buffer.id());
        glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(size), data);
        std::memcpy(cached.bytes, data, size);
        m_bytesWritten += size;
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, binding, cached.buffer.id());
}

void UniformBlockBuffers::bindFrame(const FrameBlock& block)
{
    bind(m_frame, kFrameBlockBinding, &block, sizeof block);
}

void UniformBlockBuffers::bindMaterial(const MaterialBlock& block)
{
    bind(m_material, kMaterialBlockBinding, &block, sizeof block);
}

void UniformBlockBuffers::bindPass(PassKind pass, const PassBlock& block)
{
    bind(m_pass[int(pass)], kPassBlockBinding, &block, sizeof block);
}

void bindUniformBlocks(GLuint program)
{
    const auto bindBlock = [program](const char* name, GLuint binding) {
        const GLuint index = glGetUniformBlockIndex(program, name);
        if (index != GL_INVALID_INDEX)
            glUniformBlockBinding(program, index, binding);
    };
    bindBlock("FurFrame", kFrameBlockBinding);
    bindBlock("FurMaterial", kMaterialBlockBinding);
    bindBlock("FurPass", kPassBlockBinding);
}

} // namespace fur::gl

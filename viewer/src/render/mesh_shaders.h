// SPDX-License-Identifier: GPL-3.0-or-later
// GLSL 330 core sources of the mesh pass: positions, normals and one scalar per
// vertex in; lit material or colour-map colours out (linear or log10 scale, the
// range clamped to the end colours), with a wireframe pass over it.
#pragma once

namespace meshqa::viewer {

extern const char* const kMeshVertexShader;
extern const char* const kMeshFragmentShader;

}  // namespace meshqa::viewer

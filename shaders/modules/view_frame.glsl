// The model's frame and the eye, for the view direction: the lighting, the
// fins' fade and the hidden shells' clip read these (declared once for all).

uniform mat3 uModelLinear;   // the model matrix's linear part: model directions to world
uniform mat3 uNormalMatrix;  // its inverse transpose: model normals to world
uniform vec3 uEyeFromOrigin; // the eye minus the mesh origin, world space (composed in double)

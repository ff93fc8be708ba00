  // The face's colour, computed once per triangle (flat shading).
  vec3 skFaceN = cross(vertexVCVSOutput[1].xyz - vertexVCVSOutput[0].xyz,
    vertexVCVSOutput[2].xyz - vertexVCVSOutput[0].xyz);
  // A zero-area triangle draws no pixel; its normal is only kept finite.
  skFaceN = length(skFaceN) > 0.0 ? normalize(skFaceN) : vec3(0.0, 0.0, 1.0);
//SK::FacePoint
  vec3 skFaceV = @VIEWER@;
//SK::FaceColours
  vec3 skFaceFront = clamp(sk_shade(skFaceP, skFaceN, skFaceV), 0.0, 1.0);
  vec3 skFaceBack = @BACK@;

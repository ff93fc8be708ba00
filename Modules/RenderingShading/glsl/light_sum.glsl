    // Attenuation and spot factor scale diffuse and specular.
    colour += scale * (diffuse@SPECULAR@);

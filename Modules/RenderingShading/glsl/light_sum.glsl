    // Attenuation and spot factor (and a shadow map's factor) scale diffuse and specular.
    colour += scale@SHADOW@ * (diffuse@SPECULAR@);

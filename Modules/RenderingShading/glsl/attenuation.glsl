    // OpenGL's distance attenuation 1 / (c0 + c1 d + c2 d^2).
    scale *= sk_attenuation(@LIGHT@Attenuation[i], length(toLight));

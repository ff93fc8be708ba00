    // OpenGL's specular term: Ks Il (N.H)^n.
    vec3 specular = skSpecular * @LIGHT@Specular[i] * sk_blinn_specular(N, L, V, skShininess);

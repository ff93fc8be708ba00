    // The lecture's specular term: Ks Il (R.V)^n.
    vec3 specular = skSpecular * @LIGHT@Specular[i] * sk_phong_specular(N, L, V, skShininess);

    // Lambert's diffuse term: Kd Il max(N.L, 0).
    vec3 diffuse = skDiffuse * @LIGHT@Diffuse[i] * sk_lambert(N, L);

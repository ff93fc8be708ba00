    // Cook-Torrance: Fresnel at the microfacet (dielectric by @FRESNEL@, metal by its colour), GGX,
    // Smith; the energy Fresnel reflects is taken from the diffuse term.
    real cosH = dot(sk_normalize_or(L + V, N), V);
    vec3 fresnel = mix(vec3(@FRESNEL@(cosH, skIndexOfRefraction)), sk_fresnel_schlick_f0(cosH, skDiffuse), skMetallic);
    vec3 specular = skSpecular * @LIGHT@Specular[i] * fresnel * sk_cook_torrance_specular(N, L, V, skRoughness);
    diffuse = diffuse * (vec3(1.0) - fresnel) * (1.0 - skMetallic);

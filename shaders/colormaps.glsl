// Colour maps shared by the GPU player and the inspector (no #version: spliced into a shader
// after its #version line). famc_viridis: a viridis-like sequential map, t in [0, 1] (clamped),
// 9 samples of matplotlib's viridis, linearly interpolated. famc_category: a 12-colour
// categorical palette (Tableau 10 plus two), cycled by id.

const int kFamcViridisSamples = 9;
const vec3 kFamcViridis[9] = vec3[9](
    vec3(0.267004, 0.004874, 0.329415), vec3(0.277018, 0.185228, 0.489898),
    vec3(0.212395, 0.359683, 0.551710), vec3(0.153364, 0.497000, 0.557724),
    vec3(0.122312, 0.633153, 0.530398), vec3(0.288921, 0.758394, 0.428426),
    vec3(0.626579, 0.854645, 0.223353), vec3(0.876168, 0.891125, 0.095250),
    vec3(0.993248, 0.906157, 0.143936));

const int kFamcCategories = 12;
const vec3 kFamcCategory[12] = vec3[12](
    vec3(0.122, 0.467, 0.706), vec3(1.000, 0.498, 0.055), vec3(0.173, 0.627, 0.173),
    vec3(0.839, 0.153, 0.157), vec3(0.580, 0.404, 0.741), vec3(0.549, 0.337, 0.294),
    vec3(0.890, 0.467, 0.761), vec3(0.498, 0.498, 0.498), vec3(0.737, 0.741, 0.133),
    vec3(0.090, 0.745, 0.812), vec3(0.682, 0.780, 0.910), vec3(1.000, 0.733, 0.471));

vec3 famc_viridis(float t) {
  float x = clamp(t, 0.0, 1.0) * float(kFamcViridisSamples - 1);
  int i = min(int(floor(x)), kFamcViridisSamples - 2);
  return mix(kFamcViridis[i], kFamcViridis[i + 1], x - float(i));
}

vec3 famc_category(int id) {
  return kFamcCategory[(id < 0 ? 0 : id) % kFamcCategories];
}

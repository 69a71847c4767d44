# A perfect depth camera: every effect off. Frames equal the plain render exactly.
name: ideal
range: {enabled: false}
projector_shadow: {enabled: false}
specular: {enabled: false}
grazing: {enabled: false}
thin: {enabled: false}
axial_noise: {enabled: false}
lateral_noise: {enabled: false}
quantization: {enabled: false}
correlated_noise: {enabled: false}
dark: {enabled: false}

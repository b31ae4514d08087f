# solver: Green function, section BEM, strip integration, motions. Eigen only: it starts from
# section contours and knows nothing of meshes.

#pragma once
/// `gin tsne RUN --out FILE.png`: the paper's Fig. 7. The social context vectors Z of the other
/// vehicles, collected over deterministic evaluation episodes, embedded in 2-D by t-SNE,
/// clustered by k-means on the embedding (experiments/analysis/embedding.h), with the
/// trajectories (history blue, prediction red) of each cluster drawn beside the map.

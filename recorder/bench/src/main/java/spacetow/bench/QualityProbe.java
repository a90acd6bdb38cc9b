package spacetow.bench;

/** Watches a scene's world after each update and keeps its quality figure (e.g. the deepest overlap seen). */
public interface QualityProbe {
    /** Reads the world's state after one update. */
    void observe();

    /** The figure over every update observed so far. */
    double value();
}

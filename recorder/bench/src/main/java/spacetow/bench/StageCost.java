package spacetow.bench;

/**
 * The cost of one level with the engine's stage skipping on and off, at the level's own setting.
 *
 * @param skippedNs CPU ns per simulated second with unused stages skipped (the engine's normal mode)
 * @param fullNs CPU ns per simulated second with every stage run for every body
 * @param identical both runs ended on the same ship and payload tracks, bit for bit
 */
record StageCost(String level, Setting setting, double skippedNs, double fullNs, boolean identical) {
    /** Fraction of the full cost that skipping saves. */
    double saving() {
        return 1.0 - skippedNs / fullNs;
    }
}

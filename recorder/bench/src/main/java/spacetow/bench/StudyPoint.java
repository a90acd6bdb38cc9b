package spacetow.bench;

/**
 * One measured point of the study: a scene at a setting, what it cost and what it got wrong.
 *
 * @param nsPerSimSecond CPU nanoseconds of the simulating thread per simulated second (median of the timed runs)
 * @param frontier on the scene's Pareto frontier: stable, and no cheaper stable point has an error as small
 */
record StudyPoint(String scene, String errorKind, Setting setting, double nsPerSimSecond, Outcome outcome,
        boolean frontier) {
    StudyPoint withFrontier(boolean value) {
        return new StudyPoint(scene, errorKind, setting, nsPerSimSecond, outcome, value);
    }
}

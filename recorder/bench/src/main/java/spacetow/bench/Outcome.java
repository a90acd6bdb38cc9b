package spacetow.bench;

/**
 * What one run of a study scene measured.
 *
 * @param error the scene's primary error (its {@link Scenario#errorKind()}); infinite after a blow-up
 * @param energyDrift largest |E(t) − E(0)| over the scene's energy scale, or NaN where energy is
 *     not conserved by the exact answer
 * @param maxPenetration deepest overlap seen (m), or NaN for scenes without contact
 * @param stable no blow-up (every state finite, every speed below {@link Trial#BLOW_UP_SPEED}) and
 *     penetration within {@link Trial#PENETRATION_BOUND}
 * @param note a short remark for the table (levels: whether the script still completes)
 */
record Outcome(double error, double energyDrift, double maxPenetration, boolean stable, String note) {
}

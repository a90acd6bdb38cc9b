package spacetow.bench;

/**
 * How far a point of the study lies from its scene's Pareto frontier, multiplicatively: the
 * smallest ε such that no stable point is both more than (1 + ε) times cheaper and more than
 * (1 + ε) times more accurate (ε-dominance). 0 means on the frontier. Errors below a scene's
 * {@link #resolution} count as equal, so that rounding does not put a point off the frontier.
 */
final class FrontierDistance {
    /** How far from the frontier a preset may lie on any reference scene (docs/accuracy.md, "Presets"). */
    static final double PRESET_LIMIT = 0.1;

    private FrontierDistance() {
    }

    /**
     * The smallest error difference a scene can resolve. Position errors below 1e-10 m are the
     * rounding of thousands of sub-steps (the constant-acceleration scenes reach 1e-11 m at 800
     * sub-steps per update, with no truncation error at all). The pendulum's error is its period
     * against the rigid pendulum's closed form, but its rod is a stiff connector whose stretch puts
     * the converged period 6.3e-6 off that closed form: every setting that resolves the swing lands
     * within 1e-5, and the few below the converged value get there by a cancellation of their own
     * errors against the stretch, not by being closer to the model.
     */
    static double resolution(String scene) {
        return scene.equals("pendulum") ? 1e-5 : 1e-10;
    }

    /**
     * The distance of a point of cost {@code cost} and error {@code error} from the frontier of
     * the stable points {@code costs}/{@code errors}, errors floored at {@code resolution}.
     */
    static double of(double cost, double error, double[] costs, double[] errors, double resolution) {
        double mine = Math.max(error, resolution);
        double worst = 0.0;
        for (int i = 0; i < costs.length; i++) {
            double ratio = Math.min(cost / costs[i], mine / Math.max(errors[i], resolution)) - 1.0;
            worst = Math.max(worst, ratio);
        }
        return worst;
    }
}

package crappy.dynamics;

/**
 * How one sub-step of length h advances every moving body. Every force evaluation recomputes
 * gravity, the programmer's latched forces and every connector's tension at the state being
 * evaluated, so distance-dependent forces are never assumed constant across a sub-step.
 *
 * <p>State per body is (position of the centre of mass, angle, velocity, angular velocity); the
 * slope at a state is k = (v, ω, a, α).
 */
public enum Integrator {
    /**
     * Semi-implicit (symplectic) Euler, first order: v += h·a(x); x += h·v. One force evaluation.
     * Symplectic, so an undamped oscillator's energy stays bounded instead of drifting; the usual
     * partner of an impulse contact solver. The default.
     */
    SEMI_IMPLICIT_EULER {
        @Override
        void advance(Dynamics dynamics, RungeKuttaScratch scratch, double h, double gx, double gy) {
            dynamics.evaluateForces(gx, gy);
            for (int i = 0; i < dynamics.movingCount; i++) {
                dynamics.moving[i].symplecticEulerStep(h);
            }
        }
    },
    /**
     * Improved Euler (Heun's method), second order: predict with the slope at the start, k1, then
     * re-evaluate the connector forces at the predicted state for k2 and advance by h·(k1 + k2)/2.
     * Evaluating the acceleration once and holding it constant over the step would make it first
     * order in the connector forces; re-evaluating at the predicted state is what makes it second
     * order (docs/engine.md, integrators). Exact for constant acceleration (free fall). Two force
     * evaluations.
     */
    IMPROVED_EULER {
        @Override
        void advance(Dynamics dynamics, RungeKuttaScratch scratch, double h, double gx, double gy) {
            Body[] moving = dynamics.moving;
            int n = dynamics.movingCount;
            boolean oriented = dynamics.forcesReadOrientation();
            firstStage(dynamics, scratch, h, gx, gy, oriented);
            dynamics.evaluateForces(gx, gy);
            for (int i = 0; i < n; i++) {
                scratch.addSlope(i, moving[i], 1.0);
                scratch.finishFromSlope(i, moving[i], 0.5 * h);
            }
        }
    },
    /**
     * Classical fourth-order Runge-Kutta: k1 at the start, k2 and k3 at the half step, k4 at the
     * full step, advance by h·(k1 + 2k2 + 2k3 + k4)/6. Four force evaluations; global error O(h⁴).
     */
    RK4 {
        @Override
        void advance(Dynamics dynamics, RungeKuttaScratch scratch, double h, double gx, double gy) {
            Body[] moving = dynamics.moving;
            int n = dynamics.movingCount;
            boolean oriented = dynamics.forcesReadOrientation();
            firstStage(dynamics, scratch, 0.5 * h, gx, gy, oriented);
            dynamics.evaluateForces(gx, gy);
            for (int i = 0; i < n; i++) {
                scratch.addSlope(i, moving[i], 2.0);
                scratch.stepFromStart(i, moving[i], 0.5 * h, oriented);
            }
            dynamics.evaluateForces(gx, gy);
            for (int i = 0; i < n; i++) {
                scratch.addSlope(i, moving[i], 2.0);
                scratch.stepFromStart(i, moving[i], h, oriented);
            }
            dynamics.evaluateForces(gx, gy);
            for (int i = 0; i < n; i++) {
                scratch.addSlope(i, moving[i], 1.0);
                scratch.finishFromSlope(i, moving[i], h / 6.0);
            }
        }
    };

    /**
     * Whether this integrator is exact when the acceleration is constant over a sub-step (improved
     * Euler and RK4). The engine then advances a world without connectors, whose forces cannot
     * depend on the state, by the closed form of constant acceleration over a whole iteration: the
     * same motion in exact arithmetic as every sub-step's stages, in one pass.
     */
    public boolean exactForConstantAcceleration() {
        return this != SEMI_IMPLICIT_EULER;
    }

    /**
     * The fraction f of a H² that this integrator turns into displacement when a constant
     * acceleration a acts over an iteration of length H in {@code substeps} equal sub-steps:
     * ½ for improved Euler and RK4 (exact for constant acceleration), (n + 1)/(2n) for semi-implicit
     * Euler with n sub-steps (each sub-step moves with its end velocity). Used by
     * {@link ImpulseTiming#THIS_ITERATION}.
     */
    public double constantAccelerationFraction(int substeps) {
        if (this == SEMI_IMPLICIT_EULER) {
            return (substeps + 1.0) / (2.0 * substeps);
        }
        return 0.5;
    }

    /**
     * The first stage of the Runge-Kutta methods: forces at the start, every moving body's start
     * state kept and its slope k1 added, then stepped {@code step} along k1 from the start.
     */
    private static void firstStage(Dynamics dynamics, RungeKuttaScratch scratch, double step, double gx, double gy,
            boolean oriented) {
        Body[] moving = dynamics.moving;
        dynamics.evaluateForces(gx, gy);
        for (int i = 0; i < dynamics.movingCount; i++) {
            scratch.saveStart(i, moving[i]);
            scratch.addSlope(i, moving[i], 1.0);
            scratch.stepFromStart(i, moving[i], step, oriented);
        }
    }

    /**
     * Advances every moving body of {@code dynamics} by one sub-step {@code h} under gravity (gx, gy);
     * {@code scratch}, with room for every moving body, holds the Runge-Kutta stages.
     */
    abstract void advance(Dynamics dynamics, RungeKuttaScratch scratch, double h, double gx, double gy);
}

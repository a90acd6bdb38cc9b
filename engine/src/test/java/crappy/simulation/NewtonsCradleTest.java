package crappy.simulation;

import static crappy.simulation.ConservedQuantities.kineticEnergy;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.geometry.CircleShape;
import crappy.world.Preset;
import crappy.world.World;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Simultaneous impacts: a disc at v0 into a touching row of equal discs (n in all, 2 to 8),
 * no gravity, no friction, at every preset.
 *
 * <p>The impact model is sequential pairwise impacts (ImpactPasses): each approaching pair
 * collides on its own, with restitution e, and the sweeps repeat until no pair approaches. Its
 * outcome, worked out here pair by pair in exact order ({@link #sequentialImpacts}), is the closed
 * form. With e = 1 equal masses exchange their velocities, so the momentum leaves through the last
 * disc at v0 and everything else stops, with the energy kept: asked for within 0.98·v0, 0.02·v0
 * and 1%, which leaves the rounding of n − 1 exchanges far inside. With e < 1 the pairs collide
 * again and again, each time more slowly; the engine makes the slow ones (approach below the
 * bounce threshold, 0.05 m/s, 1% of v0 = 5 m/s) inelastic instead, so each disc's velocity is
 * asked within 2% of v0 (the figure asked for) of the model's.
 *
 * <p>The row is built in both directions: with the pairs in the order the impulse travels one
 * sweep carries it to the end, against it n − 1 sweeps do, with the same outcome.
 */
class NewtonsCradleTest {
    private static final double V0 = 5.0;
    private static final double RADIUS = 0.5;

    static Stream<Arguments> rows() {
        List<Arguments> out = new ArrayList<>();
        for (Preset preset : Preset.values()) {
            for (int n = 2; n <= 8; n++) {
                for (boolean reversed : new boolean[] {false, true}) {
                    out.add(Arguments.of(preset, n, reversed));
                }
            }
        }
        return out.stream();
    }

    /** The row's discs, left to right; the first one starts 1 m short of the second, moving at V0. */
    private static List<Body> row(World world, int n, double e, boolean reversed) {
        Body[] discs = new Body[n];
        for (int j = 0; j < n; j++) {
            int i = reversed ? n - 1 - j : j;
            double x = i == 0 ? -1.0 - 2 * RADIUS : 2 * RADIUS * i;
            discs[i] = ConservedQuantities.body(world, CircleShape.of(RADIUS), x, 0, i == 0 ? V0 : 0, 0, 1, e, 0);
        }
        return List.of(discs);
    }

    private static List<Body> run(Preset preset, int n, double e, boolean reversed) {
        World world = new World(preset.config().withGravity(0, 0));
        List<Body> discs = row(world, n, e, reversed);
        ConservedQuantities.run(world, 60);
        return discs;
    }

    @ParameterizedTest(name = "{0} n={1} reversed={2}")
    @MethodSource("rows")
    void elasticRowPassesTheMomentumToTheLastDisc(Preset preset, int n, boolean reversed) {
        List<Body> discs = run(preset, n, 1.0, reversed);
        double last = discs.get(n - 1).velocity().x();
        double others = 0;
        for (int i = 0; i < n - 1; i++) {
            others = Math.max(others, Math.abs(discs.get(i).velocity().x()));
        }
        double energy = kineticEnergy(discs) / (0.5 * discs.get(0).mass() * V0 * V0);
        System.out.printf("cradle e=1 %s n=%d%s: last %.6f v0, others ≤ %.2e v0, energy %.6f%n", preset.label(), n,
                reversed ? " reversed" : "", last / V0, others / V0, energy);
        assertTrue(last >= 0.98 * V0, "last disc " + last);
        assertTrue(others < 0.02 * V0, "others up to " + others);
        assertTrue(Math.abs(energy - 1) <= 0.01, "energy " + energy);
    }

    static Stream<Arguments> inelasticRows() {
        List<Arguments> out = new ArrayList<>();
        for (Preset preset : Preset.values()) {
            for (int n = 2; n <= 8; n++) {
                for (double e : new double[] {0.5, 0.8}) {
                    out.add(Arguments.of(preset, n, e));
                }
            }
        }
        return out.stream();
    }

    @ParameterizedTest(name = "{0} n={1} e={2}")
    @MethodSource("inelasticRows")
    void inelasticRowMatchesSequentialImpacts(Preset preset, int n, double e) {
        List<Body> discs = run(preset, n, e, false);
        double[] expected = sequentialImpacts(n, e);
        double worst = 0;
        for (int i = 0; i < n; i++) {
            worst = Math.max(worst, Math.abs(discs.get(i).velocity().x() - expected[i]));
        }
        System.out.printf("cradle e=%.1f %s n=%d: last %.6f v0 (model %.6f), worst error %.2e v0%n", e, preset.label(),
                n, discs.get(n - 1).velocity().x() / V0, expected[n - 1] / V0, worst / V0);
        assertTrue(worst <= 0.02 * V0, "worst velocity error " + worst);
    }

    /**
     * The sequential-impact model's outcome: the first disc at V0, the others at rest; sweep the
     * adjacent pairs left to right, colliding each approaching pair of equal masses with
     * restitution e (v₁' = (v₁(1 − e) + v₂(1 + e))/2, v₂' = (v₁(1 + e) + v₂(1 − e))/2), until no pair approaches.
     */
    static double[] sequentialImpacts(int n, double e) {
        double[] v = new double[n];
        v[0] = V0;
        boolean changed = true;
        for (int sweep = 0; changed && sweep < 100_000; sweep++) {
            changed = false;
            for (int i = 0; i + 1 < n; i++) {
                if (v[i] - v[i + 1] > 1e-12 * V0) {
                    double a = v[i];
                    double b = v[i + 1];
                    v[i] = (a * (1 - e) + b * (1 + e)) / 2;
                    v[i + 1] = (a * (1 + e) + b * (1 - e)) / 2;
                    changed = true;
                }
            }
        }
        return v;
    }
}

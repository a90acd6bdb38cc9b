package crappy.determinism;

import crappy.dynamics.Integrator;
import crappy.world.StateHash;

/**
 * Prints the per-update hashes of {@link DeterminismScene} for every integrator at the light
 * configuration, one "INTEGRATOR update hash" line each: the child-JVM side of
 * {@link CrossJvmDeterminismTest}. Argument: the number of updates.
 */
public final class HashRunner {
    private HashRunner() {
    }

    public static void main(String[] args) {
        int updates = Integer.parseInt(args[0]);
        StringBuilder out = new StringBuilder();
        for (Integrator integrator : Integrator.values()) {
            long[] hashes = DeterminismScene.hashes(DeterminismScene.light(integrator), updates);
            for (int i = 0; i < hashes.length; i++) {
                out.append(integrator).append(' ').append(i + 1).append(' ').append(StateHash.hex(hashes[i])).append('\n');
            }
        }
        System.out.print(out);
    }
}

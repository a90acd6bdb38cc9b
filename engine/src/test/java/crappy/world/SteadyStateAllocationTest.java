package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Dynamics;
import crappy.dynamics.Integrator;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import java.lang.management.ManagementFactory;
import java.util.Arrays;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * The engine-core stages of an update (force latching, integration with connectors, clearing,
 * state hash, snapshot staging, the recorder's read-out of it) allocate nothing once warmed up: bytes allocated by this thread
 * (com.sun.management.ThreadMXBean) over a window of 20 updates must be exactly 0. This counts
 * allocations, not time, so it is deterministic: the code paths contain no {@code new} once the
 * staging arrays have grown to the scene's size.
 */
class SteadyStateAllocationTest {

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void integrationHashAndPublishingAllocateNothing(Integrator integrator) {
        Dynamics dynamics = new Dynamics();
        Body previous = dynamics.createBody(BodyDef.staticBody(CircleShape.of(0.1)));
        dynamics.insert(previous);
        for (int i = 0; i < 20; i++) {
            BodyDef def = i % 2 == 0 ? BodyDef.dynamic(CircleShape.of(0.25)) : BodyDef.dynamic(PolygonShape.box(0.3, 0.1));
            Body link = dynamics.createBody(def.withPosition(0.8 * (i + 1), -0.1 * i));
            dynamics.insert(link);
            dynamics.insert(dynamics.createConnector(new ConnectorDef(previous, new Vec2(0.1, 0.05), link,
                    new Vec2(-0.1, 0), ConnectorDef.IMPLICIT_LENGTH, 1000, 3, Truncation.partialTanh(200, 0.75),
                    false)));
            previous = link;
        }
        dynamics.insert(dynamics.createBody(BodyDef.kinematic(PolygonShape.box(1, 0.1)).withVelocity(0.5, 0)));
        SnapshotPublisher publisher = new SnapshotPublisher();
        BodyStates readOut = new BodyStates();
        long[] sink = new long[1];
        Runnable update = () -> {
            dynamics.latchUserForces();
            for (int i = 0; i < 10; i++) {
                dynamics.integrate(integrator, 1e-4, 2, 0.0, -9.81);
            }
            dynamics.clearUserForces();
            sink[0] += StateHash.of(sink[0], dynamics.bodies());
            publisher.publish(1, 0.02, sink[0], dynamics.bodies(), dynamics.connectors(), dynamics.joints().joints());
            publisher.read(readOut);
        };
        for (int i = 0; i < 200; i++) {
            update.run();
        }
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long thread = Thread.currentThread().getId();
        // A stage that allocates does so in every window; a JIT transition (deoptimisation
        // re-materialising a scalar-replaced object) happens once. So of five windows of 20 updates
        // the quietest must be exactly 0. The probe's own cost is measured empty and subtracted.
        long[] windows = new long[5];
        for (int w = 0; w < windows.length; w++) {
            long probeStart = threads.getThreadAllocatedBytes(thread);
            long probeOverhead = threads.getThreadAllocatedBytes(thread) - probeStart;
            long before = threads.getThreadAllocatedBytes(thread);
            for (int i = 0; i < 20; i++) {
                update.run();
            }
            windows[w] = threads.getThreadAllocatedBytes(thread) - before - probeOverhead;
        }
        assertEquals(0, Arrays.stream(windows).min().getAsLong(),
                "bytes allocated per window of 20 updates of the engine-core stages: " + Arrays.toString(windows));
    }
}

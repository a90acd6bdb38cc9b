package reference;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The poses box2d/driver.c wrote for its untimed run (little-endian: int32 bodies, int32 updates,
 * the bodies' masses, then per step and body the origin's x, y and the angle, all doubles), read as
 * a {@link ReferenceWorld} whose {@link #step} moves to the next step's poses.
 */
final class Box2dPoses implements ReferenceWorld {
    private final ByteBuffer data;
    private final int bodies;
    private final int updates;
    private final double[] masses;
    private final double[] pose;
    private int stepped;

    Box2dPoses(Path file) throws IOException {
        data = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        bodies = data.getInt();
        updates = data.getInt();
        long expected = 8L + 8L * bodies + 24L * bodies * updates;
        if (data.capacity() != expected) {
            throw new IllegalArgumentException(file + ": " + data.capacity() + " bytes but " + bodies + " bodies and "
                    + updates + " updates make " + expected);
        }
        masses = new double[bodies];
        for (int i = 0; i < bodies; i++) {
            masses[i] = data.getDouble();
        }
        pose = new double[3 * bodies];
    }

    int updates() {
        return updates;
    }

    @Override
    public void step() {
        if (stepped == updates) {
            throw new IllegalStateException("the driver wrote " + updates + " steps, no more");
        }
        for (int k = 0; k < pose.length; k++) {
            pose[k] = data.getDouble();
        }
        stepped++;
    }

    @Override
    public int bodyCount() {
        return bodies;
    }

    @Override
    public double mass(int i) {
        return masses[i];
    }

    @Override
    public double originX(int i) {
        return pose[3 * i];
    }

    @Override
    public double originY(int i) {
        return pose[3 * i + 1];
    }

    @Override
    public double angle(int i) {
        return pose[3 * i + 2];
    }
}

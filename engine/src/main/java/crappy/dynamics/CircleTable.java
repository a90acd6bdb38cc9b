package crappy.dynamics;

import crappy.collision.Pose;
import crappy.geometry.CircleShape;
import crappy.geometry.Shape;
import java.util.Arrays;

/**
 * The broad phase's circles, by body index: whether a body's shape is a circle, its local centre
 * and radius (fixed with the body) and its world centre at the pose {@link PairFinder} last placed
 * it at. The narrow phase reads a circle pair from these flat arrays (a pile of circles is made of
 * little else) instead of through the bodies' shapes and poses; the centre is computed by the
 * same {@link Pose#worldX}, {@link Pose#worldY} a shape placed at the pose gets, so the values are
 * those, bit for bit.
 */
final class CircleTable {
    private boolean[] circle = new boolean[16];
    private double[] localX = new double[16];
    private double[] localY = new double[16];
    private double[] radius = new double[16];
    private double[] centreX = new double[16];
    private double[] centreY = new double[16];

    /** Room for {@code capacity} indexes, keeping what is there. */
    void grow(int capacity) {
        circle = Arrays.copyOf(circle, capacity);
        localX = Arrays.copyOf(localX, capacity);
        localY = Arrays.copyOf(localY, capacity);
        radius = Arrays.copyOf(radius, capacity);
        centreX = Arrays.copyOf(centreX, capacity);
        centreY = Arrays.copyOf(centreY, capacity);
    }

    /** The body whose shape is {@code shape} now has index {@code index}. */
    void assign(int index, Shape shape) {
        boolean isCircle = shape instanceof CircleShape;
        circle[index] = isCircle;
        if (isCircle) {
            CircleShape c = (CircleShape) shape;
            localX[index] = c.center().x();
            localY[index] = c.center().y();
            radius[index] = c.radius();
        }
    }

    /** The body at {@code index} has been placed at {@code pose}: a circle's world centre follows. */
    void place(int index, Pose pose) {
        if (circle[index]) {
            centreX[index] = pose.worldX(localX[index], localY[index]);
            centreY[index] = pose.worldY(localX[index], localY[index]);
        }
    }

    boolean circle(int index) {
        return circle[index];
    }

    double centreX(int index) {
        return centreX[index];
    }

    double centreY(int index) {
        return centreY[index];
    }

    double radius(int index) {
        return radius[index];
    }
}

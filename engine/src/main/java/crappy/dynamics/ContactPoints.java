package crappy.dynamics;

import java.util.Arrays;

/**
 * A reusable read-out of the contact points of the last iteration of an update: the values each
 * {@link ContactPoint} holds, point by point in the same order, in arrays that grow but are never
 * reallocated once big enough. For readers that visit every update (the trace recorder), which
 * would otherwise build a list and a record per point per update. Not thread-safe: one reader
 * owns one instance, and it holds the last update's points until it is filled again.
 */
public final class ContactPoints {
    static final int INTS = 2;
    static final int DOUBLES = 7;
    private static final int X = 0;
    private static final int Y = 1;
    private static final int NORMAL_X = 2;
    private static final int NORMAL_Y = 3;
    private static final int SEPARATION = 4;
    private static final int NORMAL_IMPULSE = 5;
    private static final int TANGENT_IMPULSE = 6;

    private int count;
    private int[] ints = new int[0];
    private double[] doubles = new double[0];

    /** Empties the read-out, keeping its arrays. */
    void clear() {
        count = 0;
    }

    /** Appends one point, growing the arrays only when they are full. */
    void add(int bodyA, int bodyB, double x, double y, double normalX, double normalY, double separation,
            double normalImpulse, double tangentImpulse) {
        if (count * INTS == ints.length) {
            int capacity = Math.max(8, 2 * count);
            ints = Arrays.copyOf(ints, capacity * INTS);
            doubles = Arrays.copyOf(doubles, capacity * DOUBLES);
        }
        ints[count * INTS] = bodyA;
        ints[count * INTS + 1] = bodyB;
        int d = count * DOUBLES;
        doubles[d + X] = x;
        doubles[d + Y] = y;
        doubles[d + NORMAL_X] = normalX;
        doubles[d + NORMAL_Y] = normalY;
        doubles[d + SEPARATION] = separation;
        doubles[d + NORMAL_IMPULSE] = normalImpulse;
        doubles[d + TANGENT_IMPULSE] = tangentImpulse;
        count++;
    }

    /** How many points the last update had. */
    public int count() {
        return count;
    }

    /** See {@link ContactPoint#bodyA()}. */
    public int bodyA(int i) {
        return ints[i * INTS];
    }

    /** See {@link ContactPoint#bodyB()}. */
    public int bodyB(int i) {
        return ints[i * INTS + 1];
    }

    /** See {@link ContactPoint#x()}. */
    public double x(int i) {
        return doubles[i * DOUBLES + X];
    }

    /** See {@link ContactPoint#y()}. */
    public double y(int i) {
        return doubles[i * DOUBLES + Y];
    }

    /** See {@link ContactPoint#normalX()}. */
    public double normalX(int i) {
        return doubles[i * DOUBLES + NORMAL_X];
    }

    /** See {@link ContactPoint#normalY()}. */
    public double normalY(int i) {
        return doubles[i * DOUBLES + NORMAL_Y];
    }

    /** See {@link ContactPoint#separation()}. */
    public double separation(int i) {
        return doubles[i * DOUBLES + SEPARATION];
    }

    /** See {@link ContactPoint#normalImpulse()}. */
    public double normalImpulse(int i) {
        return doubles[i * DOUBLES + NORMAL_IMPULSE];
    }

    /** See {@link ContactPoint#tangentImpulse()}. */
    public double tangentImpulse(int i) {
        return doubles[i * DOUBLES + TANGENT_IMPULSE];
    }

    /** Point {@code i} as the record {@link ContactPoint} (allocates; for tests and display). */
    public ContactPoint point(int i) {
        return new ContactPoint(bodyA(i), bodyB(i), x(i), y(i), normalX(i), normalY(i), separation(i),
                normalImpulse(i), tangentImpulse(i));
    }
}

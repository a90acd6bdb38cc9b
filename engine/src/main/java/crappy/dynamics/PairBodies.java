package crappy.dynamics;

import java.util.Arrays;

/**
 * What the narrow phase's pair loop and the contacts it writes read of each body, by body index,
 * in flat arrays: the filter's bits, whether it is asleep, its material and its centre of mass.
 * A pile of bodies meets each body in several pairs per iteration, and reading these from the
 * bodies themselves chases one object per pair end, spread over several cache lines; here the
 * values of neighbouring bodies sit together.
 *
 * <p>Two kinds of value, kept up to date by {@link PairFinder}: those that change only with
 * {@link Dynamics#version} (id, type, tags, mask, whether a joint or connector excludes some
 * partner, intangible, callbacks, friction, restitution, slop), written by {@link #describe}
 * whenever that changes; and those of the iteration (centre of mass, asleep), written by
 * {@link #place} for every body that gets a broad-phase proxy, when it gets it, and by
 * {@link #markAwake} when the narrow phase wakes a body. Bodies without a proxy are in no pair,
 * so their slots are never read. The values are copies of the bodies' own, so everything
 * computed from them is what it was from the bodies, bit for bit.
 */
final class PairBodies {
    private int[] id = new int[16];
    private boolean[] isStatic = new boolean[16];
    private int[] tags = new int[16];
    private int[] mask = new int[16];
    /** Some joint or connector with collisions disabled joins the body to another: ask the body. */
    private boolean[] excludes = new boolean[16];
    private boolean[] intangible = new boolean[16];
    private boolean[] callbacks = new boolean[16];
    private double[] friction = new double[16];
    private double[] restitution = new double[16];
    private double[] slop = new double[16];
    private boolean[] asleep = new boolean[16];
    private double[] centreX = new double[16];
    private double[] centreY = new double[16];

    /** Room for {@code capacity} indexes, keeping what is there. */
    void grow(int capacity) {
        id = Arrays.copyOf(id, capacity);
        isStatic = Arrays.copyOf(isStatic, capacity);
        tags = Arrays.copyOf(tags, capacity);
        mask = Arrays.copyOf(mask, capacity);
        excludes = Arrays.copyOf(excludes, capacity);
        intangible = Arrays.copyOf(intangible, capacity);
        callbacks = Arrays.copyOf(callbacks, capacity);
        friction = Arrays.copyOf(friction, capacity);
        restitution = Arrays.copyOf(restitution, capacity);
        slop = Arrays.copyOf(slop, capacity);
        asleep = Arrays.copyOf(asleep, capacity);
        centreX = Arrays.copyOf(centreX, capacity);
        centreY = Arrays.copyOf(centreY, capacity);
    }

    /** The values of {@code b}, at {@code index}, that change only with {@link Dynamics#version}. */
    void describe(int index, Body b) {
        id[index] = b.id();
        isStatic[index] = b.type() == BodyType.STATIC;
        tags[index] = b.tags();
        mask[index] = b.canCollideWith();
        excludes[index] = b.excludesSomePartner();
        intangible[index] = b.isIntangible();
        callbacks[index] = b.callbacks() != BodyCallbacks.NONE;
        friction[index] = b.friction();
        restitution[index] = b.restitution();
        slop[index] = b.slop;
    }

    /** The iteration's values of {@code b}, at {@code index}: its centre of mass and whether it is asleep. */
    void place(int index, Body b) {
        centreX[index] = b.centerX();
        centreY[index] = b.centerY();
        asleep[index] = b.asleep;
    }

    /** The narrow phase has woken the body at {@code index}. */
    void markAwake(int index) {
        asleep[index] = false;
    }

    /** {@link ContactFilter#mayTouch} of the bodies at {@code ia} and {@code ib} ({@code a}, {@code b}). */
    boolean mayTouch(int ia, int ib, Body a, Body b) {
        return ContactFilter.mayTouch(isStatic[ia], tags[ia], mask[ia], isStatic[ib], tags[ib], mask[ib])
                && !(excludes[ia] && a.cannotCollideWith(b)) && !(excludes[ib] && b.cannotCollideWith(a));
    }

    int id(int index) {
        return id[index];
    }

    boolean asleep(int index) {
        return asleep[index];
    }

    boolean intangible(int index) {
        return intangible[index];
    }

    boolean hasCallbacks(int index) {
        return callbacks[index];
    }

    double friction(int index) {
        return friction[index];
    }

    double restitution(int index) {
        return restitution[index];
    }

    double slop(int index) {
        return slop[index];
    }

    double centreX(int index) {
        return centreX[index];
    }

    double centreY(int index) {
        return centreY[index];
    }
}

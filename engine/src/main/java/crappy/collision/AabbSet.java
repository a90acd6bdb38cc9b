package crappy.collision;

import crappy.geometry.Aabb;
import java.util.Arrays;

/**
 * A growable list of (id, bounds) proxies in primitive arrays, so the broad phase reads bounds
 * without touching body objects or allocating. Filled by the world each iteration; reused.
 */
public final class AabbSet {
    private int size;
    private int[] ids = new int[16];
    private double[] minX = new double[16];
    private double[] minY = new double[16];
    private double[] maxX = new double[16];
    private double[] maxY = new double[16];

    public void clear() {
        size = 0;
    }

    /** Adds a proxy; {@code id} must be >= 0 (body ids are). */
    public void add(int id, double minX, double minY, double maxX, double maxY) {
        if (id < 0) {
            throw new IllegalArgumentException("proxy id must be >= 0 but was " + id);
        }
        if (size == ids.length) {
            grow();
        }
        ids[size] = id;
        this.minX[size] = minX;
        this.minY[size] = minY;
        this.maxX[size] = maxX;
        this.maxY[size] = maxY;
        size++;
    }

    /** Replaces the bounds of proxy {@code i}, keeping its id. */
    void set(int i, double minX, double minY, double maxX, double maxY) {
        this.minX[i] = minX;
        this.minY[i] = minY;
        this.maxX[i] = maxX;
        this.maxY[i] = maxY;
    }

    public void add(int id, Aabb box) {
        add(id, box.minX(), box.minY(), box.maxX(), box.maxY());
    }

    /** Makes room for {@code capacity} proxies at once, so filling up to that many later allocates nothing. */
    public void reserve(int capacity) {
        if (capacity > ids.length) {
            resize(Math.max(capacity, 2 * ids.length));
        }
    }

    private void grow() {
        resize(ids.length * 2);
    }

    private void resize(int n) {
        ids = Arrays.copyOf(ids, n);
        minX = Arrays.copyOf(minX, n);
        minY = Arrays.copyOf(minY, n);
        maxX = Arrays.copyOf(maxX, n);
        maxY = Arrays.copyOf(maxY, n);
    }

    public int size() {
        return size;
    }

    public int id(int i) {
        return ids[i];
    }

    public double minX(int i) {
        return minX[i];
    }

    public double minY(int i) {
        return minY[i];
    }

    public double maxX(int i) {
        return maxX[i];
    }

    public double maxY(int i) {
        return maxY[i];
    }

    /** Closed-interval overlap of proxies i and j (touching counts, so no contact is missed). */
    public boolean overlaps(int i, int j) {
        // & rather than &&: four well-mixed outcomes are cheaper computed than branched on
        return minX[i] <= maxX[j] & minX[j] <= maxX[i] & minY[i] <= maxY[j] & minY[j] <= maxY[i];
    }
}

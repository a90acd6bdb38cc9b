package crappy.dynamics;

import java.util.Arrays;

/**
 * The callback stage, after the impulses: {@code collidedWith} on both bodies of every touching
 * contact in pair (id) order, then {@code collidedWithTags} once per body that touched anything,
 * in id order, with the OR of the tags of everything it touched. Reads the contacts; writes
 * nothing of the simulation (what the callbacks do is theirs).
 *
 * <p>Deterministic because contacts are in pair order and the second round walks the touched
 * bodies in ascending order of their {@link Body#index() index}, which is id order, read off a bit
 * set of them (one bit per index), which also keeps the stage free of allocation: a general sort
 * would allocate its run buffers on large inputs. Indexing by index rather than id keeps the
 * arrays bounded by the bodies in the world.
 */
final class CallbackDispatch {
    private int[] tagsHitByIndex = new int[16];
    private Body[] hitByIndex = new Body[16];
    /** Bit {@code i} of word {@code i / 64} is set while the body at index {@code i} has touched something this round. */
    private long[] touchedBits = new long[1];

    /** Fires the callbacks of {@code contacts}, whose bodies have indexes up to {@code maxBodyIndex}. */
    void dispatch(ContactSet contacts, int maxBodyIndex) {
        if (hitByIndex.length <= maxBodyIndex) {
            int cap = Math.max(maxBodyIndex + 1, 2 * hitByIndex.length);
            tagsHitByIndex = Arrays.copyOf(tagsHitByIndex, cap);
            hitByIndex = Arrays.copyOf(hitByIndex, cap);
            touchedBits = Arrays.copyOf(touchedBits, (cap + 63) >>> 6);
        }
        boolean touched = false;
        for (int k = 0; k < contacts.count; k++) {
            if (!contacts.touching[k]) {
                continue;
            }
            Body a = contacts.bodyA[k];
            Body b = contacts.bodyB[k];
            // a body without callbacks (BodyCallbacks.NONE, whose methods do nothing) is neither
            // told nor marked: the calls the others get, and their order, are the same
            BodyCallbacks toA = a.callbacks();
            BodyCallbacks toB = b.callbacks();
            boolean toldA = toA != BodyCallbacks.NONE;
            boolean toldB = toB != BodyCallbacks.NONE;
            if (toldA) {
                toA.collidedWith(b.view());
            }
            if (toldB) {
                toB.collidedWith(a.view());
            }
            if (toldA) {
                markHit(a, b.tags());
            }
            if (toldB) {
                markHit(b, a.tags());
            }
            touched |= toldA || toldB;
        }
        if (touched) {
            dispatchTags(maxBodyIndex);
        }
    }

    /** How many bodies the per-body arrays have room for. */
    int capacity() {
        return hitByIndex.length;
    }

    /** Records that {@code body} touched something tagged {@code tags}. */
    private void markHit(Body body, int tags) {
        int index = body.index;
        tagsHitByIndex[index] |= tags;
        hitByIndex[index] = body;
        touchedBits[index >>> 6] |= 1L << index;
    }

    /** The second round: {@code collidedWithTags} per touched body in ascending index (id) order, clearing the marks. */
    private void dispatchTags(int maxBodyIndex) {
        for (int word = 0, words = (maxBodyIndex >>> 6) + 1; word < words; word++) {
            long bits = touchedBits[word];
            touchedBits[word] = 0L;
            while (bits != 0L) {
                int index = (word << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                int tags = tagsHitByIndex[index];
                Body body = hitByIndex[index];
                tagsHitByIndex[index] = 0;
                hitByIndex[index] = null;
                body.callbacks().collidedWithTags(tags);
            }
        }
    }
}

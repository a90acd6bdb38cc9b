package spacetow.desktop;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.NavigableSet;
import java.util.TreeSet;

/**
 * The updates of a trace's keyframes, asked about by position rather than held: a trace read a
 * window at a time states them by its keyframe interval, so they are a grid (the branch update it
 * starts at, then every multiple of the interval after it up to its length) answered by arithmetic,
 * storing nothing per keyframe whatever interval the file declares; a trace already in memory has
 * them as the keys of its map.
 */
abstract sealed class Keyframes {
    /** The greatest keyframe at or before {@code update}, or null. */
    abstract Long floor(long update);

    /** The least keyframe after {@code update}, or null. */
    abstract Long higher(long update);

    /** The greatest keyframe before {@code update}, or null. */
    final Long lower(long update) {
        return update == Long.MIN_VALUE ? null : floor(update - 1);
    }

    final boolean contains(long update) {
        Long floor = floor(update);
        return floor != null && floor == update;
    }

    /** The keyframes from {@code from} on, ascending, at most {@code limit} of them (for tests and listings). */
    final List<Long> first(long from, int limit) {
        List<Long> found = new ArrayList<>();
        for (Long k = higher(from - 1); k != null && found.size() < limit; k = higher(k)) {
            found.add(k);
        }
        return found;
    }

    /** The keyframes of a trace starting after update {@code start} (0, or a branch's parent update), every {@code every} updates (0: none) up to {@code length}. */
    static Keyframes grid(long start, long every, long length) {
        return new Grid(start, every, length);
    }

    /** Exactly the updates {@code updates}. */
    static Keyframes of(NavigableSet<Long> updates) {
        return new Listed(Collections.unmodifiableNavigableSet(new TreeSet<>(updates)));
    }

    private static final class Grid extends Keyframes {
        private final long start;
        private final long every;
        private final long length;

        Grid(long start, long every, long length) {
            this.start = start;
            this.every = every;
            this.length = length;
        }

        @Override
        Long floor(long update) {
            if (every > 0) {
                long multiple = Math.floorDiv(Math.min(update, length), every) * every;
                if (multiple > start) {
                    return multiple;
                }
            }
            return start > 0 && start <= update ? start : null;
        }

        @Override
        Long higher(long update) {
            if (start > 0 && update < start) {
                return start;
            }
            if (every <= 0) {
                return null;
            }
            long after = Math.max(update, Math.max(start, 0));
            long multiple = Math.floorDiv(after, every) + 1;
            if (multiple > length / every) {
                return null;
            }
            return multiple * every;
        }
    }

    private static final class Listed extends Keyframes {
        private final NavigableSet<Long> updates;

        Listed(NavigableSet<Long> updates) {
            this.updates = updates;
        }

        @Override
        Long floor(long update) {
            return updates.floor(update);
        }

        @Override
        Long higher(long update) {
            return updates.higher(update);
        }
    }
}

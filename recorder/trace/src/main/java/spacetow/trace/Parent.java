package spacetow.trace;

/**
 * The trace a branched trace continues ({@code record --from-trace T --at N}): the parent's file
 * name (without directories), the SHA-256 of its bytes, the update of the parent the branch starts
 * from, and the state hash of the parent's run after that update. The branch's first message is a
 * keyframe of that update; its updates are numbered on from it, so they line up with the parent's.
 *
 * <p>The file name and SHA-256 say which file the branch was made from, and change whenever that
 * file is written again (re-encoded with other recording options, re-blessed): they are for a
 * person, and {@code diff} only notes them. What identifies the start is {@link #start()}: the
 * update and the state hash there, with the level, configuration and seed the branch shares with
 * its parent; they stay the same however the parent is encoded, and change only when the parent's
 * run up to that update does.
 *
 * @param stateHash the state hash after update {@code update}, of the definition the branch's
 *     {@code hash_version} names; 0 for a branch recorded before it was written down (unknown)
 */
public record Parent(String file, String sha256, long update, long stateHash) {
    public Parent {
        if (update < 1) {
            throw new IllegalArgumentException("a branch starts after update 1 or later of its parent but was given "
                    + update);
        }
    }

    /** This parent without the file it was read from: what two branches from the same run share. */
    public Parent start() {
        return new Parent("", "", update, stateHash);
    }
}

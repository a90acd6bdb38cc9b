/**
 * Output files written safely, for every command that writes: {@link spacetow.files.OutputFile}
 * claims an output (refusing inputs, special files, existing files unless replacing, other
 * writers' outputs), writes it to a unique temporary file and renames it into place when
 * complete; {@link spacetow.files.ExclusiveLock} is the lock it holds meanwhile, also used to
 * guard a whole folder (golden/). Depends on nothing but the JDK.
 */
package spacetow.files;

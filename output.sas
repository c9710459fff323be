begin_version
3
end_version
begin_metric
0
end_metric
19
begin_variable
var0
-1
2
Atom opened(cabinet)
NegatedAtom opened(cabinet)
end_variable
begin_variable
var1
-1
2
Atom opened(left-drawer)
NegatedAtom opened(left-drawer)
end_variable
begin_variable
var2
-1
2
Atom opened(right-drawer)
NegatedAtom opened(right-drawer)
end_variable
begin_variable
var3
-1
5
Atom at(object1, cabinet)
Atom at(object1, desk)
Atom at(object1, left-drawer)
Atom at(object1, right-drawer)
Atom in(object1, robot_0)
end_variable
begin_variable
var4
-1
5
Atom at(object10, cabinet)
Atom at(object10, desk)
Atom at(object10, left-drawer)
Atom at(object10, right-drawer)
Atom in(object10, robot_0)
end_variable
begin_variable
var5
-1
5
Atom at(object11, cabinet)
Atom at(object11, desk)
Atom at(object11, left-drawer)
Atom at(object11, right-drawer)
Atom in(object11, robot_0)
end_variable
begin_variable
var6
-1
5
Atom at(object12, cabinet)
Atom at(object12, desk)
Atom at(object12, left-drawer)
Atom at(object12, right-drawer)
Atom in(object12, robot_0)
end_variable
begin_variable
var7
-1
5
Atom at(object13, cabinet)
Atom at(object13, desk)
Atom at(object13, left-drawer)
Atom at(object13, right-drawer)
Atom in(object13, robot_0)
end_variable
begin_variable
var8
-1
5
Atom at(object14, cabinet)
Atom at(object14, desk)
Atom at(object14, left-drawer)
Atom at(object14, right-drawer)
Atom in(object14, robot_0)
end_variable
begin_variable
var9
-1
5
Atom at(object2, cabinet)
Atom at(object2, desk)
Atom at(object2, left-drawer)
Atom at(object2, right-drawer)
Atom in(object2, robot_0)
end_variable
begin_variable
var10
-1
5
Atom at(object3, cabinet)
Atom at(object3, desk)
Atom at(object3, left-drawer)
Atom at(object3, right-drawer)
Atom in(object3, robot_0)
end_variable
begin_variable
var11
-1
5
Atom at(object4, cabinet)
Atom at(object4, desk)
Atom at(object4, left-drawer)
Atom at(object4, right-drawer)
Atom in(object4, robot_0)
end_variable
begin_variable
var12
-1
5
Atom at(object5, cabinet)
Atom at(object5, desk)
Atom at(object5, left-drawer)
Atom at(object5, right-drawer)
Atom in(object5, robot_0)
end_variable
begin_variable
var13
-1
5
Atom at(object6, cabinet)
Atom at(object6, desk)
Atom at(object6, left-drawer)
Atom at(object6, right-drawer)
Atom in(object6, robot_0)
end_variable
begin_variable
var14
-1
5
Atom at(object7, cabinet)
Atom at(object7, desk)
Atom at(object7, left-drawer)
Atom at(object7, right-drawer)
Atom in(object7, robot_0)
end_variable
begin_variable
var15
-1
5
Atom at(object8, cabinet)
Atom at(object8, desk)
Atom at(object8, left-drawer)
Atom at(object8, right-drawer)
Atom in(object8, robot_0)
end_variable
begin_variable
var16
-1
5
Atom at(object9, cabinet)
Atom at(object9, desk)
Atom at(object9, left-drawer)
Atom at(object9, right-drawer)
Atom in(object9, robot_0)
end_variable
begin_variable
var17
-1
2
Atom grasped(robot_0)
NegatedAtom grasped(robot_0)
end_variable
begin_variable
var18
-1
2
Atom goal0()
NegatedAtom goal0()
end_variable
0
begin_state
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
1
18 0
end_goal
105
begin_operator
close-cabinet robot_0
1
17 1
1
0 0 0 1
1
end_operator
begin_operator
close-left-drawer robot_0
1
17 1
1
0 1 0 1
1
end_operator
begin_operator
close-right-drawer robot_0
1
17 1
1
0 2 0 1
1
end_operator
begin_operator
grasp-from-desk robot_0 object1
0
2
0 3 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object10
0
2
0 4 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object11
0
2
0 5 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object12
0
2
0 6 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object13
0
2
0 7 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object14
0
2
0 8 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object2
0
2
0 9 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object3
0
2
0 10 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object4
0
2
0 11 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object5
0
2
0 12 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object6
0
2
0 13 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object7
0
2
0 14 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object8
0
2
0 15 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-desk robot_0 object9
0
2
0 16 1 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object1
1
1 0
2
0 3 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object10
1
1 0
2
0 4 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object11
1
1 0
2
0 5 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object12
1
1 0
2
0 6 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object13
1
1 0
2
0 7 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object14
1
1 0
2
0 8 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object2
1
1 0
2
0 9 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object3
1
1 0
2
0 10 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object4
1
1 0
2
0 11 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object5
1
1 0
2
0 12 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object6
1
1 0
2
0 13 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object7
1
1 0
2
0 14 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object8
1
1 0
2
0 15 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-left-drawer robot_0 object9
1
1 0
2
0 16 2 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object1
1
2 0
2
0 3 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object10
1
2 0
2
0 4 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object11
1
2 0
2
0 5 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object12
1
2 0
2
0 6 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object13
1
2 0
2
0 7 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object14
1
2 0
2
0 8 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object2
1
2 0
2
0 9 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object3
1
2 0
2
0 10 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object4
1
2 0
2
0 11 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object5
1
2 0
2
0 12 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object6
1
2 0
2
0 13 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object7
1
2 0
2
0 14 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object8
1
2 0
2
0 15 3 4
0 17 1 0
1
end_operator
begin_operator
grasp-from-right-drawer robot_0 object9
1
2 0
2
0 16 3 4
0 17 1 0
1
end_operator
begin_operator
open-cabinet robot_0
1
17 1
1
0 0 1 0
1
end_operator
begin_operator
open-left-drawer robot_0
1
17 1
1
0 1 1 0
1
end_operator
begin_operator
open-right-drawer robot_0
1
17 1
1
0 2 1 0
1
end_operator
begin_operator
place-in-cabinet robot_0 object1
1
0 0
2
0 3 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object10
1
0 0
2
0 4 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object11
1
0 0
2
0 5 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object12
1
0 0
2
0 6 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object13
1
0 0
2
0 7 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object14
1
0 0
2
0 8 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object2
1
0 0
2
0 9 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object3
1
0 0
2
0 10 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object4
1
0 0
2
0 11 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object5
1
0 0
2
0 12 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object6
1
0 0
2
0 13 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object7
1
0 0
2
0 14 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object8
1
0 0
2
0 15 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-cabinet robot_0 object9
1
0 0
2
0 16 4 0
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object1
1
1 0
2
0 3 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object10
1
1 0
2
0 4 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object11
1
1 0
2
0 5 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object12
1
1 0
2
0 6 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object13
1
1 0
2
0 7 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object14
1
1 0
2
0 8 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object2
1
1 0
2
0 9 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object3
1
1 0
2
0 10 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object4
1
1 0
2
0 11 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object5
1
1 0
2
0 12 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object6
1
1 0
2
0 13 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object7
1
1 0
2
0 14 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object8
1
1 0
2
0 15 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-left-drawer robot_0 object9
1
1 0
2
0 16 4 2
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object1
1
2 0
2
0 3 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object10
1
2 0
2
0 4 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object11
1
2 0
2
0 5 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object12
1
2 0
2
0 6 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object13
1
2 0
2
0 7 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object14
1
2 0
2
0 8 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object2
1
2 0
2
0 9 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object3
1
2 0
2
0 10 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object4
1
2 0
2
0 11 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object5
1
2 0
2
0 12 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object6
1
2 0
2
0 13 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object7
1
2 0
2
0 14 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object8
1
2 0
2
0 15 4 3
0 17 -1 1
1
end_operator
begin_operator
place-in-right-drawer robot_0 object9
1
2 0
2
0 16 4 3
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object1
0
2
0 3 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object10
0
2
0 4 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object11
0
2
0 5 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object12
0
2
0 6 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object13
0
2
0 7 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object14
0
2
0 8 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object2
0
2
0 9 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object3
0
2
0 10 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object4
0
2
0 11 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object5
0
2
0 12 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object6
0
2
0 13 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object7
0
2
0 14 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object8
0
2
0 15 4 1
0 17 -1 1
1
end_operator
begin_operator
place-on-desk robot_0 object9
0
2
0 16 4 1
0 17 -1 1
1
end_operator
begin_operator
reach_goal0 
17
3 0
4 3
5 0
6 3
7 0
8 3
9 3
10 0
11 3
12 0
13 3
14 0
15 3
16 0
0 1
1 1
2 1
1
0 18 -1 0
1
end_operator
0

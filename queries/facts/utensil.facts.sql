-- utensil(label): labels listed in utensils.txt.
select label from utensils
